# expect: linear_rate.yaml:13:9: error: 'weights.rate': input-rate terms are built for the unicycle model only (not yet ltv/lti)
name: bad
precision: float64
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
horizon: 20
sample_time: 0.1
weights:
  Q: [1, 0.1]
  R: [0.01]
  rate: [1]
constraints:
  input:
    lower: [-1]
    upper: [1]
