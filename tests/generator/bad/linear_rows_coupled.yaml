# expect: linear_rows_coupled.yaml:20:10: error: 'constraints.rows[0]' has both C and D: a row coupling x_k and u_k is not supported yet (give a group on the state, C, or on the input, D)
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
