# expect: linear_affine_ellipsoid.yaml:18:5: error: an ellipsoidal terminal set together with an affine term in the dynamics is not supported (the solver shifts the states by the affine term's response): give a terminal box instead
name: bad
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
  c: [0, 0.01]
horizon: 10
sample_time: 0.1
tracking: true
weights:
  Q: [1, 1]
  R: [0.1]
constraints:
  input:
    lower: [-1]
  terminal:
    type: ellipsoid
    alpha: 1
solver:
  method: admm_riccati
