# expect: ipm_ellipsoid.yaml:18:11: error: 'solver.method: ipm_riccati' has no terminal ellipsoid: use admm_riccati, or a box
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
constraints:
  terminal:
    type: ellipsoid
    alpha: 1.0
solver:
  method: ipm_riccati
