# expect: grids/nan.txt:9:1: error: 'nan' is not finite
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model:
    type: grid
    files: [grids/good.txt, grids/nan.txt, grids/good.txt]
