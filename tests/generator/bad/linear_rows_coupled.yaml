# expect: linear_rows_coupled.yaml:21:10: error: 'constraints.rows[0]': C has 2 rows and D 1: a coupled group's row i is C[i] x_k + D[i] u_k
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
      C: [[1, 1], [0, 1]]
      D: [[1]]
      upper: [1]
