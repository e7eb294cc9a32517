# expect: mpem/no_coefficients.yaml:13:5: error: 'Coil_0.Src_0' must have exactly one of A_Coeff and B_Coeff (the other ~ or absent), it has neither
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model: {type: mpem, file: mpem/no_coefficients.yaml}
