# The fast-replanning RodBot MPC with input-rate terms: rodbot_mpc_fast.yaml (N = 40, T_s = 0.1 s, replanned at
# 10 Hz) with a weight on each step of the input and a box on it in place of its R on ω − ω_r. Lengths in mm.
# Replanned on every third noisy 30 Hz frame with R = 0 and no rate terms, the command jumps between its bound
# and lower values (ω reversed 68–80 times a minute in the loop and obstacle scenarios). A weight of 30 on each
# step of ω (the first measured from the command in force) and a rate box — the field plane turning at most
# 1.5 rad/s², the rolling frequency changing at most 2 mm/s² (from rest to full speed in 0.5 s, so the robot
# still stops at an obstacle within a few stages) — stop it and halve ω's variation against rodbot_mpc_fast;
# the sweep is in docs/simulation.md. Its QP carries the input in force as state (nx 5): a replan costs 1.6–1.9×
# rodbot_mpc_fast's on the M4F, over 100 ms at 168 MHz in H's worst case (BENCHMARKS.md): a variant, not the 10 Hz spec.
name: rodbot_mpc_fast_rate
precision: float32
length_unit: mm
model:
  type: unicycle
horizon: 40
sample_time: 0.1
weights:
  Q: [0.1, 0.1, 100]
  R: [0, 0]
  rate: [0, 30]   # on Δv, Δω per stage (weights.rate)
  P: [1, 1, 1000]
constraints:
  input:
    v: [0, 1]
    omega: [-0.39269908169872414, 0.39269908169872414]
  input_rate:      # per second: Δu_k / T_s
    v: [-2, 2]
    omega: [-1.5, 1.5]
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
