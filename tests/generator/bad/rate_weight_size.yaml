# expect: rate_weight_size.yaml:10:9: error: 'weights.rate' must be a list of 2 numbers
name: bad
precision: float64
model:
  type: unicycle
horizon: 4
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
  rate: [1, 2, 3]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]
