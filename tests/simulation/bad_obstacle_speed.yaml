# An obstacle faster than the robot: refused at its velocity's line.
name: bad_obstacle_speed
solver: rodbot_mpc
duration: 10
path: {type: circle, radius: 2.0, speed: 0.5}
robot_radius: 0.25
obstacles:
  - center: [2.1, 0.0]
    velocity: [1.0, 0.5]
    radius: 0.25
