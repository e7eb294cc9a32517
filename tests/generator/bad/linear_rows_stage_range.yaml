# expect: linear_rows_stage_range.yaml:21:16: error: 'constraints.rows[0].stages[0]' must be 1..10 (is 0)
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
      stages: [0, 10]
