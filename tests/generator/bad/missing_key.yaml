# expect: missing_key.yaml:2:1: error: missing required key 'horizon'
name: bad
precision: float64
model:
  type: unicycle
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]