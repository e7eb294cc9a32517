# expect: linear_constraints_scalar.yaml:12:14: error: 'constraints' must be a mapping
name: bad
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
horizon: 10
sample_time: 0.1
weights:
  Q: [1, 0.1]
  R: [0.01]
constraints: terminalbox
