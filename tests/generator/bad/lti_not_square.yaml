# expect: lti_not_square.yaml:5:6: error: 'model.A' must be square (nx×nx)
name: bad
model:
  type: lti
  A: [[1, 0.1]]
  B: [[0.005], [0.1]]
horizon: 10
sample_time: 0.1
weights:
  Q: [1, 1]
