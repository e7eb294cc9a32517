# expect: coils_grid_mismatch.yaml:10:29: error: calibration file 'grids/other_axes.txt' has a different grid from 'grids/good.txt'
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model:
    type: grid
    files: [grids/good.txt, grids/other_axes.txt, grids/good.txt]
