# expect: coils_mode_rows.yaml:8:19: error: 'coils.mapping.mode: field_zero_gradient' needs at least 8 coils (3 field + 5 gradient rows), the system has 3
name: bad
coils:
  count: 3
  model: {type: dipole, dipoles: [{position: [0.05, 0, 0], moment: [1e-7, 0, 0]}, {position: [0, 0.05, 0], moment: [0, 1e-7, 0]}, {position: [0, 0, -0.05], moment: [0, 0, 1e-7]}]}
  current_limit: 8
  workspace: {min: [-0.005, -0.005, -0.005], max: [0.005, 0.005, 0.005]}
  mapping: {mode: field_zero_gradient}
