# examples/linear/lateral_ltv.yaml with input-rate terms: a weight on each step of both inputs and a bound on
# the steering rate's steps only (float64 does not need every input bounded), so that the rate box binds in the
# saturating family and the trim's steps are free.
name: lateral_rate
precision: float64
model:
  type: ltv
  nx: 3
  nu: 2
horizon: 10
sample_time: 0.2
weights:
  Q: [[1, 0.1, 0], [0.1, 2, 0], [0, 0, 0.1]]
  R: [0.01, 0]
  P: [10, 20, 1]
  rate: [0.1, 0.02]
constraints:
  input:
    lower: [-0.5, -0.2]
    upper: [0.5, 0.2]
  input_rate:
    lower: [-1, -.inf]
    upper: [1, .inf]
  state:
    lower: [-1, -0.6, -.inf]
    upper: [1, 0.6, .inf]
  terminal:
    type: box
    half_widths: [0.5, 0.3, 1]
solver:
  method: ipm_riccati
  max_iterations: 40
