# expect: ltv_huge_nx.yaml:6:7: error: 'model.nx' must be 1..64 (is 99999999999999999999)
name: lateral
precision: float64
model:
  type: ltv
  nx: 99999999999999999999
  nu: 2
horizon: 10
sample_time: 0.2
weights:
  Q: [[1, 0.1, 0], [0.1, 2, 0], [0, 0, 0.1]]
  R: [0.01, 0]          # the trim is free of cost: H only positive semidefinite
  P: [10, 20, 1]
constraints:
  input:
    lower: [-0.5, -0.2]
    upper: [0.5, 0.2]
  state:
    lower: [-1, -0.6, -.inf]
    upper: [1, 0.6, .inf]
  terminal:
    type: box
    half_widths: [0.5, 0.3, 1]
solver:
  max_iterations: 4000
  eps_abs: 1e-6
  eps_rel: 1e-6
