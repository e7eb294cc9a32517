# 10 Hz (rodbot_mpc_fast) variant of moving_walk.yaml. An obstacle on a random walk (issue 30): the 2 mm circle at 0.5 mm/s, an obstacle of radius 0.25 mm centred
# 0.1 mm outside it where obstacle.yaml has its static one, wandering 0.03 mm/√s per axis (≈ 0.23 mm in a minute);
# the walk is the seed's own.
name: moving_walk_fast
solver: rodbot_mpc_fast
duration: 60
replan_rate: 10
path: {type: circle, radius: 2.0, speed: 0.5}
initial_offset: [0.1, -0.1, 0.05]
obstacles:
  - {center: [2.1, 0.0], radius: 0.25, walk: 0.03}
robot_radius: 0.25
transient: 5
detour: {enabled: true, margin: 0.01, omega_min: 0.15}
