# expect: mpem/unlisted_coil.yaml:23:1: error: coil 'Coil_2' is not in 'Coil_List' (its place in the current vector is unknown)
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model: {type: mpem, file: mpem/unlisted_coil.yaml}
