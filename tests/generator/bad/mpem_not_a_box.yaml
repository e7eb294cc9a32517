# expect: mpem/not_a_box.yaml:3:3: error: 'Workspace_Dimensions' must be a box: three [min, max] pairs (x, y, z) in metres
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model: {type: mpem, file: mpem/not_a_box.yaml}
