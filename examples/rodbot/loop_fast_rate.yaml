# Loop following, fast replanning with input-rate terms (rodbot_mpc_fast_rate.yaml): a limaçon with an inner loop,
# 10 mm workspace; 0.5 mm/s, slowed where the curvature would need more than 0.8 · π/8 rad/s.
# The fast-replanning variant: the same 4 s look-ahead at T_s = 0.1 s (N = 40), replanned at 10 Hz.
name: loop_fast_rate
solver: rodbot_mpc_fast_rate
duration: 120
replan_rate: 10
path: {type: limacon, a: 2.5, b: 1.5, speed: 0.5}
initial_offset: [0.2, -0.2, 0.1]
robot_radius: 0.25
transient: 10
# Disturbances: the harsher plant of docs/simulation.md (slip 0.7 ± 20 % in patches vs the controller's 0.8,
# heading lag 0.2 s and drift, step-out at 80 %, vision 30 Hz with noise, latency, lost frames and outliers).
