# expect: lti_sample_time_underflow.yaml:8:14: error: 'sample_time' = 1e-999 underflows (the smallest magnitude is 1.17549e-38): write 0 if zero is meant
name: bad
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
horizon: 10
sample_time: 1e-999
weights:
  Q: [1, 0.1]
  R: [0.01]
  P: [1, 1]
