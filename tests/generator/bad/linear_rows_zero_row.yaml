# expect: linear_rows_zero_row.yaml:19:11: error: 'constraints.rows[0].C[0]' is a zero row: it constrains nothing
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
      C: [[0, 0]]
      upper: [1]
