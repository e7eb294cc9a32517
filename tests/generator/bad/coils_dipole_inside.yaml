# expect: coils_dipole_inside.yaml:6:35: error: dipole 1 is within 0.1 mm of the workspace: its field is singular there
name: bad
coils:
  count: 3
  model: {type: dipole, dipoles: [{position: [0.05, 0, 0], moment: [1e-7, 0, 0]},
                                  {position: [0, 0.001, 0], moment: [0, 1e-7, 0]}, {position: [0, 0, -0.05], moment: [0, 0, 1e-7]}]}
  current_limit: 8
  workspace: {min: [-0.005, -0.005, -0.005], max: [0.005, 0.005, 0.005]}
  mapping: {mode: field}
