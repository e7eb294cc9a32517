# expect: wrong_type.yaml:6:10: error: 'horizon' must be a number, not 'four'
name: bad
precision: float64
model:
  type: unicycle
horizon: four
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]