# expect: linear_cross_rate.yaml:14:6: error: 'weights.S' together with input-rate terms is not supported yet (the cross weight on the input in force)
name: bad
precision: float64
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
  S: [[0.1], [0]]
  rate: [0.1]
constraints:
  input:
    lower: [-1]
    upper: [1]
  rows:
    - name: wall
      C: [[1, 1]]
      upper: [1]
