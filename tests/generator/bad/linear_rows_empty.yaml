# expect: linear_rows_empty.yaml:19:10: error: 'constraints.rows[0].C' must be a non-empty list of rows of 2 numbers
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
      C: []
      upper: [1]
