# expect: rate_not_zero.yaml:15:12: error: 'constraints.input_rate.omega' must contain 0 (holding the input in force is always allowed)
name: bad
precision: float64
model:
  type: unicycle
horizon: 4
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]
  input_rate:
    omega: [0.1, 0.4]
