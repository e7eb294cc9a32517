# expect: linear_rows_soft_zero.yaml:22:17: error: 'constraints.rows[0].soft.weight' must be positive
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
      soft:
        weight: 0
