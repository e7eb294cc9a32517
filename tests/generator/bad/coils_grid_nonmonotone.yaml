# expect: grids/nonmonotone.txt:4:1: error: axis y is not increasing (min 0.005, max -0.005)
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model:
    type: grid
    files: [grids/nonmonotone.txt, grids/good.txt, grids/good.txt]
