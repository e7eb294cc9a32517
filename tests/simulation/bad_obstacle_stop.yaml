# An obstacle that stops before it appears: refused at its stop_at's line.
name: bad_obstacle_stop
solver: rodbot_mpc
duration: 10
path: {type: circle, radius: 2.0, speed: 0.5}
robot_radius: 0.25
obstacles:
  - {center: [2.1, 0.0], radius: 0.25, velocity: [0.1, 0.0], appear_at: 5,
     stop_at: 3}
