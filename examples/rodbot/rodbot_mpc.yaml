# The RodBot MPC of Pieters et al. (RA-L 2016): horizon 4 at 1 Hz, P = Q = diag(1, 1, 1000), R = 0,
# 0 ≤ v ≤ 1 mm/s, |ω| ≤ π/8 rad/s, robot width 500 µm. Lengths in mm.
name: rodbot_mpc
precision: float32
length_unit: mm
model:
  type: unicycle
horizon: 4
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
  R: [0, 0]
  P: [1, 1, 1000]
constraints:
  input:
    v: [0, 1]
    omega: [-0.39269908169872414, 0.39269908169872414]
  workspace:
    x: [-5, 5]
    y: [-5, 5]
  obstacles:
    max: 2
    robot_radius: 0.25
    safety_margin: 0.0
solver:
  # float32: tolerances of 1e-4 (the cross-check's float32 bound on the inputs is 1e-3 mm/s, rad/s);
  # polishing then usually lands far below them.
  max_iterations: 4000
  eps_abs: 1e-4
  eps_rel: 1e-4
  rho: 0.1
  sigma: 1e-6
  alpha: 1.6
  check_every: 5
