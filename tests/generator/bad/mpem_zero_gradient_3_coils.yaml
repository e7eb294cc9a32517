# expect: mpem_zero_gradient_3_coils.yaml:8:19: error: 'coils.mapping.mode: field_zero_gradient' needs at least 8 coils (3 field + 5 gradient rows), the system has 3
# Navion's case: 3 coils cannot hold the field and zero the 5 gradient entries
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field_zero_gradient}
  model: {type: mpem, file: mpem/good.yaml}
