# expect: linear_rate_not_zero.yaml:15:5: error: 'constraints.input_rate' entry 1 must contain 0 (holding the input in force is always allowed)
name: bad
precision: float64
model:
  type: ltv
  nx: 2
  nu: 2
horizon: 5
sample_time: 0.1
weights:
  Q: [1, 0.1]
  P: [1, 0.1]
constraints:
  input_rate:
    lower: [-1, 0.5]
    upper: [1, 2]
