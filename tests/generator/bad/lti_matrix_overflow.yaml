# expect: lti_matrix_overflow.yaml:6:17: error: 'model.B[1][0]' = -1e999 is out of range (the largest magnitude is 3.40282e+38)
name: bad
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [-1e999]]
horizon: 10
sample_time: 0.1
weights:
  Q: [1, 0.1]
  R: [0.01]
  P: [1, 1]
