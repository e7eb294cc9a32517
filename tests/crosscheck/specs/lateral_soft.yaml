# Test spec: the ltv example (examples/linear/lateral_ltv.yaml) with its state bounds and terminal box soft
# (exact penalty, weight 100). Soft rows that end up violated are polished with their multiplier fixed at
# the weight; before that, 48 of 520 instances of this spec failed (65 without the preconditioner), most
# by running to the iteration cap.
# A linear time-varying example: lateral error dynamics of a vehicle along a path, linearised about a speed
# profile that changes over the horizon (the user supplies A_k, B_k at every solve). States: lateral
# offset [mm], heading error [rad], heading-error rate [rad/s]; inputs: steering rate [rad/s²] and a lateral
# trim [mm/s].
name: lateral_soft
precision: float64
model:
  type: ltv
  nx: 3
  nu: 2
horizon: 10
sample_time: 0.2
weights:
  Q: [[1, 0.1, 0], [0.1, 2, 0], [0, 0, 0.1]]
  R: [0.01, 0]          # the trim is free of cost: H only positive semidefinite
  P: [10, 20, 1]
constraints:
  input:
    lower: [-0.5, -0.2]
    upper: [0.5, 0.2]
  state:
    lower: [-1, -0.6, -.inf]
    upper: [1, 0.6, .inf]
    soft: {weight: 100}
  terminal:
    type: box
    half_widths: [0.5, 0.3, 1]
    soft: {weight: 100}
solver:
  max_iterations: 4000
  eps_abs: 1e-6
  eps_rel: 1e-6
