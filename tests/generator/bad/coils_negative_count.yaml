# expect: coils_negative_count.yaml:4:10: error: 'coils.count' must be 3..16 (is -3)
name: bad
coils:
  count: -3
  model: {type: dipole, dipoles: [{position: [0.05, 0, 0], moment: [1e-7, 0, 0]}, {position: [0, 0.05, 0], moment: [0, 1e-7, 0]}, {position: [0, 0, -0.05], moment: [0, 0, 1e-7]}]}
  current_limit: 8
  workspace: {min: [-0.005, -0.005, -0.005], max: [0.005, 0.005, 0.005]}
  mapping: {mode: field}
