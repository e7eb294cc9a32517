# expect: linear_bounds.yaml:16:13: error: 'constraints.input.lower[0]' is .inf: a lower bound of that sign excludes everything
name: bad
model:
  type: ltv
  nx: 2
  nu: 1
horizon: 10
sample_time: 0.1
weights:
  Q: [1, 1]
constraints:
  state:
    lower: [-1, 2]
    upper: [1, .inf]
  input:
    lower: [.inf]
