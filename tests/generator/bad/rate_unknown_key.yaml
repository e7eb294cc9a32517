# expect: rate_unknown_key.yaml:16:5: error: unknown key 'theta' in 'constraints.input_rate'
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
    v: [-1, 1]
    theta: [-1, 1]
