# expect: mpem/empty_axis.yaml:3:5: error: 'Workspace_Dimensions[0]' is empty: min 0.01 is not below max -0.01
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model: {type: mpem, file: mpem/empty_axis.yaml}
