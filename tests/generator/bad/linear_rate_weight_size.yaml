# expect: linear_rate_weight_size.yaml:12:9: error: 'weights.rate' must be a list of 1 numbers
name: bad
precision: float64
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
horizon: 20
sample_time: 0.1
weights:
  Q: [1, 0.1]
  rate: [1, 2]
