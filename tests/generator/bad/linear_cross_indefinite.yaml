# expect: linear_cross_indefinite.yaml:13:6: error: 'weights.S' makes the stage cost indefinite: [[Q, S], [Sᵀ, R]] has the eigenvalue -0.546586 (it must be positive semidefinite)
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
  S: [[1], [0]]
constraints:
  input:
    lower: [-1]
    upper: [1]
  rows:
    - name: wall
      C: [[1, 1]]
      upper: [1]
