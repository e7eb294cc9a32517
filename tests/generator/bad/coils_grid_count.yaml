# expect: coils_grid_count.yaml:10:12: error: 'coils.model.files' must list 3 calibration files (coils.count)
name: bad
precision: float64
coils:
  count: 3
  current_limit: 8
  mapping: {mode: field}
  model:
    type: grid
    files: [grids/good.txt, grids/good.txt]
