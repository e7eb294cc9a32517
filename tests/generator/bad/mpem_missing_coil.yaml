# expect: mpem/missing_coil.yaml:9:5: error: coil 'Coil_2' is in 'Coil_List' but has no entry in the file
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model: {type: mpem, file: mpem/missing_coil.yaml}
