# expect: float32_eps.yaml:16:12: error: 'solver.eps_abs' and 'solver.eps_rel' below 1e-6 cannot be met in float32
name: bad
precision: float32
model:
  type: unicycle
horizon: 4
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]

solver:
  eps_abs: 1e-8
  eps_rel: 1e-8