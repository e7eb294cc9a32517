# expect: syntax.yaml:7:12: error: YAML syntax
name: bad
precision: float64
model:
  type: unicycle
horizon: [4
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]