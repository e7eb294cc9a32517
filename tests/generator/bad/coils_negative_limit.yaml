# expect: coils_negative_limit.yaml:6:18: error: 'coils.current_limit' must be positive
name: bad
coils:
  count: 3
  model: {type: dipole, dipoles: [{position: [0.05, 0, 0], moment: [1e-7, 0, 0]}, {position: [0, 0.05, 0], moment: [0, 1e-7, 0]}, {position: [0, 0, -0.05], moment: [0, 0, 1e-7]}]}
  current_limit: [8, -1, 8]
  workspace: {min: [-0.005, -0.005, -0.005], max: [0.005, 0.005, 0.005]}
  mapping: {mode: field}
