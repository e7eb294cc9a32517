# Obstacle avoidance, fast replanning (N = 40, T_s = 0.1 s at 10 Hz): a circle of radius 2 mm at constant v_r = 0.5 mm/s,
# ω_r = 0.25 rad/s, with a static obstacle of radius 0.25 mm on it (centre 0.1 mm outside the circle); the boundary for the robot centre is
# r_O + r_R = 0.5 mm.
name: obstacle_fast
solver: rodbot_mpc_fast
duration: 60
replan_rate: 10
path: {type: circle, radius: 2.0, speed: 0.5}
initial_offset: [0.1, -0.1, 0.05]
obstacles:
  - {center: [2.1, 0.0], radius: 0.25}
robot_radius: 0.25
transient: 5
# The detour planned on the reference (rodbot_sim --detour on; docs/simulation.md), with the solver's 0.01 mm
# safety margin. Its turning rate kept at 0.15 rad/s or more: a detour that turns the other way round the
# obstacle is ~20 % closer to the reference (RMS) but reverses ω twice per pass, and the MPC's corrections about
# a reference turning at nearly zero reverse it more often still.
detour: {enabled: false, margin: 0.01, omega_min: 0.15}
