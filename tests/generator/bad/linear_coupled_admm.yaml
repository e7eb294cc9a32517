# expect: linear_coupled_admm.yaml:19:5: error: a cross weight S or rows coupling x_k and u_k (C and D) need solver.method ipm_riccati
name: bad
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
horizon: 10
sample_time: 0.1
tracking: true
weights:
  Q: [1, 1]
  R: [0.1]

constraints:
  input:
    lower: [-1]
    upper: [1]
  rows:
    - name: wall
      C: [[1, 1]]
      D: [[1]]
      upper: [1]
solver:
  method: admm_riccati
