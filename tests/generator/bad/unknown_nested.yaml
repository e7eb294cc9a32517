# expect: unknown_nested.yaml:12:5: error: unknown key 'vmax' in 'constraints.input'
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
    vmax: [0, 1]
    omega: [-0.4, 0.4]