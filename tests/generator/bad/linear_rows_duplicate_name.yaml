# expect: linear_rows_duplicate_name.yaml:21:13: error: 'constraints.rows[1].name': a second group named 'wall'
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
      upper: [1]
    - name: wall
      C: [[1, -1]]
      upper: [1]
