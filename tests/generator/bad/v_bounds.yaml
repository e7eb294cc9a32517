# expect: v_bounds.yaml:12:8: error: 'constraints.input.v' is [1, 0]: the lower bound exceeds the upper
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
    v: [1, 0]
    omega: [-0.4, 0.4]