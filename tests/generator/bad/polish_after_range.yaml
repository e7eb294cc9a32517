# expect: polish_after_range.yaml:16:17: error: 'solver.polish_after' must be 0..max_iterations (0: no early try)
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
  max_iterations: 100
  polish_after: 500
