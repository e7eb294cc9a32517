# Obstacle avoidance (paper Figs. 7-8): a circle of radius 2 mm at constant v_r = 0.5 mm/s,
# ω_r = 0.25 rad/s, with a static obstacle of radius 0.25 mm on it (centre 0.1 mm outside the circle); the boundary for the robot centre is
# r_O + r_R = 0.5 mm.
name: obstacle
solver: rodbot_mpc
duration: 60
replan_rate: 1
path: {type: circle, radius: 2.0, speed: 0.5}
initial_offset: [0.1, -0.1, 0.05]
obstacles:
  - {center: [2.1, 0.0], radius: 0.25}
robot_radius: 0.25
transient: 5
# The detour planned on the reference (rodbot_sim --detour on; docs/simulation.md): it keeps the solver's
# 0.22 mm safety margin, else the half-spaces at the (planned) reference would push the robot out to it anyway.
detour: {enabled: false, margin: 0.22}
