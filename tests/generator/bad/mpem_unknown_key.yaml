# expect: mpem_unknown_key.yaml:8:45: error: unknown key 'files' in 'coils.model' (did you mean 'file'?)
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model: {type: mpem, file: mpem/good.yaml, files: [a.yaml]}
