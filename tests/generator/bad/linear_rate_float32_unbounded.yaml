# expect: linear_rate_float32_unbounded.yaml:13:9: error: a float32 spec with input-rate terms bounds every input's steps: input 0 has no bound in 'constraints.input_rate' (float64 does not need it)
name: bad
precision: float32
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
horizon: 20
sample_time: 0.1
weights:
  Q: [1, 0.1]
  R: [0.01]
  rate: [1]
constraints:
  input:
    lower: [-1]
    upper: [1]
