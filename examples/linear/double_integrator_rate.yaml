# The double integrator of double_integrator.yaml with a slew-limited force: the actuator's force changes by at
# most 5 per second (0.5 a step at T = 0.1 s), and each step of it is weighted. The QP then carries the force in
# force as a state (magmpc/linear.h); the API stays the model's: set_previous_input before each solve.
name: dint_rate
precision: float32
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
horizon: 20
sample_time: 0.1
weights:
  Q: [1, 0.1]
  R: [0.01]
  P: riccati            # of (A, B, Q, R): the rate terms are not in it
  rate: [0.05]          # on each step Δu_k = u_k − u_{k−1}
constraints:
  input:
    lower: [-1]
    upper: [1]
  input_rate:           # per second; a float32 spec bounds every input's steps
    lower: [-5]
    upper: [5]
  state:
    lower: [-.inf, -1.5]
    upper: [.inf, 1.5]
solver:
  method: ipm_riccati
  max_iterations: 40
