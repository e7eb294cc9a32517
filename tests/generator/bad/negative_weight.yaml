# expect: negative_weight.yaml:9:10: error: 'weights.Q' has a negative weight -1
name: bad
precision: float64
model:
  type: unicycle
horizon: 4
sample_time: 1.0
weights:
  Q: [1, -1, 1000]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]