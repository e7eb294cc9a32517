# expect: mpem_offset_twice.yaml:9:17: error: 'coils.offset_field' is given by the calibration's Offset entry already (with its gradient)
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model: {type: mpem, file: mpem/offset.yaml}
  offset_field: [0, 0, 1e-3]
