# expect: horizon_zero.yaml:6:10: error: 'horizon' must be 1..500
name: bad
precision: float64
model:
  type: unicycle
horizon: 0
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]