# An obstacle that appears (issue 30): at 20 s an obstacle of radius 0.25 mm comes into view on the path where
# the reference will be at 23 s (1.5 mm ahead of the robot), drifting at 0.05 mm/s across it.
name: moving_appear
solver: rodbot_mpc
duration: 60
replan_rate: 1
path: {type: circle, radius: 2.0, speed: 0.5}
initial_offset: [0.1, -0.1, 0.05]
obstacles:
  - {center: [-1.017, -1.722], radius: 0.25, velocity: [0.05, 0.0], appear_at: 20}
robot_radius: 0.25
transient: 5
detour: {enabled: true, margin: 0.22}
