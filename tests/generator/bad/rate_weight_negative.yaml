# expect: rate_weight_negative.yaml:10:13: error: 'weights.rate' must not be negative
name: bad
precision: float64
model:
  type: unicycle
horizon: 4
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
  rate: [1, -2]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]
