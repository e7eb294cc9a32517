# expect: lti_riccati_unstabilisable.yaml:12:6: error: 'weights.P: riccati': (A, B) is not stabilisable: B cannot steer the mode at eigenvalue 1.2
name: bad
model:
  type: lti
  A: [[1.2, 0], [0, 1]]
  B: [[0], [1]]
horizon: 10
sample_time: 0.1
weights:
  Q: [1, 1]
  R: [1]
  P: riccati
