# expect: grids/overflow.txt:9:1: error: '1e999' is not finite
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model:
    type: grid
    files: [grids/good.txt, grids/overflow.txt, grids/good.txt]
