name: gen_test
precision: float64
length_unit: mm
model:
  type: unicycle
horizon: 6
sample_time: 0.5
weights:
  Q: [[1, 0, 0], [0, 1, 0], [0, 0, 100]]
  R: [0.01, 0.01]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]
  turning:
    kappa: 4.0
  workspace:
    x: [-5, 5]
    y: [-5, 5]
    soft: {weight: 50}
  obstacles:
    max: 3
    robot_radius: 0.25
    safety_margin: 0.05
  terminal:
    type: box
    half_widths: [0.5, 0.5, 0.3]
solver:
  max_iterations: 2000
  eps_abs: 1e-6
  eps_rel: 1e-6
