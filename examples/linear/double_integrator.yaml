# A linear time-invariant example: a double integrator (position, velocity) driven by a bounded force,
# regulated to the origin with the LQR cost-to-go as terminal weight and its level set as terminal set.
name: dint
precision: float32
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
horizon: 20
sample_time: 0.1
weights:
  Q: [1, 0.1]
  R: [0.01]
  P: riccati            # discrete algebraic Riccati equation of (A, B, Q, R)
constraints:
  input:
    lower: [-1]
    upper: [1]
  state:
    lower: [-.inf, -1.5]  # no position bound; speed within ±1.5
    upper: [.inf, 1.5]
  terminal:
    type: ellipsoid     # x_Nᵀ P x_N ≤ alpha
    alpha: 2.0
solver:
  max_iterations: 2000
  eps_abs: 1e-4
  eps_rel: 1e-4
  check_every: 5
