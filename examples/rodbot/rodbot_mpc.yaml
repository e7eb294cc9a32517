# The RodBot MPC of Pieters et al. (RA-L 2016): horizon 4 at 1 Hz, P = Q = diag(1, 1, 1000), R = 0,
# 0 ≤ v ≤ 1 mm/s, |ω| ≤ π/8 rad/s, robot width 500 µm. Lengths in mm.
# (Obstacles soft, with a 0.22 mm margin: see below.)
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
    # The half-spaces hold at the sample instants only: in 1 s at up to 1 mm/s the robot can cut a chord of
    # a disc whose ends are outside it. A chord of length 1 mm reaches r − √(r² − 0.25) into a disc of radius
    # r; for it to stay out of r_O + r_R = 0.5 mm the boundary needs r ≥ √0.5, i.e. a 0.21 mm margin.
    safety_margin: 0.22
    # Soft (exact penalty): where the hard half-spaces cannot all be met — the robot inside a boundary, an
    # obstacle appearing on it, a reference through an obstacle that the robot cannot get around within
    # the horizon — the solve still gives the least-violating command instead of "infeasible". The weight is
    # far above the constraints’ multipliers, so when the hard problem is feasible the solution is its.
    soft: {weight: 100}
solver:
  # The generator's default method, ipm_riccati (an interior point on the Riccati step, polished on its active
  # set): its worst case is a few iterations more than its median (docs/solver.md). The cap bounds a replan's
  # work; the manifest states its M4F instruction count.
  max_iterations: 30
