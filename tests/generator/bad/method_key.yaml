# expect: method_key.yaml:15:8: error: 'solver.rho' belongs to solver.method admm_riccati, not ipm_riccati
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
  max_iterations: 30
  rho: 0.1
