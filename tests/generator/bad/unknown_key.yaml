# expect: unknown_key.yaml:6:1: error: unknown key 'horizn' (did you mean 'horizon'?)
name: bad
precision: float64
model:
  type: unicycle
horizn: 4
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]