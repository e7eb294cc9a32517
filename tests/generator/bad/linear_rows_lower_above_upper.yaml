# expect: linear_rows_lower_above_upper.yaml:20:14: error: 'constraints.rows[0]' entry 0: the lower bound 2 exceeds the upper bound 1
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
      lower: [2]
      upper: [1]
