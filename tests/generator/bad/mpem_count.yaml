# expect: mpem_count.yaml:8:29: error: 'mpem/good.yaml' lists 3 coils in its Coil_List, 'coils.count' is 4
name: bad
precision: float64
coils:
  count: 4
  current_limit: 8
  mapping: {mode: field}
  model: {type: mpem, file: mpem/good.yaml}
