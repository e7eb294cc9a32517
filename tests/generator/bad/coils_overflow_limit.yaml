# expect: coils_overflow_limit.yaml:6:22: error: 'coils.current_limit[1]' = 1e999 is out of range (the largest magnitude is 3.40282e+38)
name: bad
coils:
  count: 3
  model: {type: dipole, dipoles: [{position: [0.05, 0, 0], moment: [1e-7, 0, 0]}, {position: [0, 0.05, 0], moment: [0, 1e-7, 0]}, {position: [0, 0, -0.05], moment: [0, 0, 1e-7]}]}
  current_limit: [8, 1e999, 8]
  workspace: {min: [-0.005, -0.005, -0.005], max: [0.005, 0.005, 0.005]}
  mapping: {mode: field}
