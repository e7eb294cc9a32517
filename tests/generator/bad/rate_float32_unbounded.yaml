# expect: rate_float32_unbounded.yaml:16:5: error: a float32 spec with input-rate terms bounds every input's steps: give 'constraints.input_rate.v' (float64 does not need it)
name: bad
precision: float32
model:
  type: unicycle
horizon: 4
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
  rate: [0, 30]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]
  input_rate:
    omega: [-1.5, 1.5]
