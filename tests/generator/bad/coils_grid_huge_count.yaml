# expect: grids/huge_count.txt:1:1: error: expected whole numbers
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model:
    type: grid
    files: [grids/good.txt, grids/huge_count.txt, grids/good.txt]
