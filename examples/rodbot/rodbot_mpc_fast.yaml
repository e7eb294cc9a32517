# The fast-replanning RodBot MPC: the same 4 s look-ahead as rodbot_mpc.yaml at a 10× finer step
# (N = 40, T_s = 0.1 s), for replanning at 10 Hz. Weights scaled by the step so that the stage cost
# per second matches the paper's (Q·T_s); the terminal weight kept. Lengths in mm.
# R on ω (the paper's R is 0): replanned on every third noisy 30 Hz frame with R = 0, the command jumps between
# its bound and lower values (ω reversed 68–80 times a minute in the loop and obstacle scenarios); a weight on
# ω − ω_r of 10 per stage stops it (docs/simulation.md has the sweep) and halves the loop's error.
name: rodbot_mpc_fast
precision: float32
length_unit: mm
model:
  type: unicycle
horizon: 40
sample_time: 0.1
weights:
  Q: [0.1, 0.1, 100]
  R: [0, 10]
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
    # a chord of 0.1 mm (0.1 s at 1 mm/s) reaches 2.5 µm into a 0.5 mm disc: 10 µm of margin
    safety_margin: 0.01
    soft: {weight: 100}   # as in rodbot_mpc.yaml
solver:
  # The generator's default method, ipm_riccati (an interior point on the Riccati step, polished on its active
  # set): its worst case is a few iterations more than its median (docs/solver.md). The cap bounds a replan's
  # work; the manifest states its M4F instruction count.
  max_iterations: 30
