# expect: scaling_range.yaml:15:23: error: 'solver.scaling_iterations' must be 0..50
name: bad
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
horizon: 10
sample_time: 0.1
weights:
  Q: [1, 0.1]
  R: [0.01]
  P: [1, 1]
solver:
  method: admm_riccati
  scaling_iterations: -1
