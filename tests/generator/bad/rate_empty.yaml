# expect: rate_empty.yaml:14:15: error: 'constraints.input_rate' bounds v or omega (or both): [lo, hi] per second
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
  input_rate: {}
