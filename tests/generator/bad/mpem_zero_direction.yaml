# expect: mpem/zero_direction.yaml:21:23: error: 'Coil_1.Src_0.Source_Direction' is zero: a source needs an axis
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model: {type: mpem, file: mpem/zero_direction.yaml}
