# expect: grids/truncated.txt:11:1: error: expected 8 grid points, found 6 (file ends here)
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model:
    type: grid
    files: [grids/good.txt, grids/good.txt, grids/truncated.txt]
