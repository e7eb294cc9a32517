# expect: linear_workspace_budget.yaml:13:24: error: the workspace needs 1837744 bytes, more than 'solver.max_workspace_bytes' 131072 (a shorter horizon, fewer states or rows, or float32 needs less)
name: bad
model:
  type: ltv
  nx: 40
  nu: 20
horizon: 50
sample_time: 0.1
weights:
  Q: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
  P: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
solver:
  max_workspace_bytes: 131072   # a 128 KiB board
