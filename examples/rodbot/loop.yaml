# Loop following (paper Figs. 5-6): a limaçon with an inner loop, r(φ) = 1.5 + 2.5 cos φ mm, inside the
# 10 mm workspace; 0.5 mm/s, slowed where the curvature would need more than 0.8 · π/8 rad/s.
# P = Q = diag(1, 1, 1000), R = 0, N = 4, replanned at 1 Hz (examples/rodbot/rodbot_mpc.yaml).
name: loop
solver: rodbot_mpc
duration: 120
replan_rate: 1
path: {type: limacon, a: 2.5, b: 1.5, speed: 0.5}
initial_offset: [0.2, -0.2, 0.1]
robot_radius: 0.25
transient: 10
# Disturbances: the harsher plant of docs/simulation.md (slip 0.7 ± 20 % in patches vs the controller's 0.8,
# heading lag 0.2 s and drift, step-out at 80 %, vision 30 Hz with noise, latency, lost frames and outliers).
