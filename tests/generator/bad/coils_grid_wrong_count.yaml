# expect: grids/wrong_count.txt:2:1: error: 2 x 2 x 2 points, but line 1 says 9
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model:
    type: grid
    files: [grids/good.txt, grids/good.txt, grids/wrong_count.txt]
