# expect: mpem/source_inside.yaml:27:22: error: source 'Coil_2/Src_0' lies inside the workspace: its field is singular there
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model: {type: mpem, file: mpem/source_inside.yaml}
