# expect: ltv_riccati.yaml:11:6: error: 'weights.P: riccati' needs dynamics in the spec: an lti model, or an ltv one's 'model.nominal' A and B
name: bad
model:
  type: ltv
  nx: 2
  nu: 1
horizon: 10
sample_time: 0.1
weights:
  Q: [1, 1]
  P: riccati
