# Two obstacles that close a gap (issue 30): on either side of the path where the reference is at 15 s, 1.2 mm
# out and in, they close on it at 0.1 mm/s each and stop at 7.5 s 0.45 mm from it: their centres 0.9 mm apart,
# less than the 1 mm the robot (boundary r_O + r_R = 0.5 mm each) needs to pass between them. The robot must
# go round the outer one or the inner one (or wait: it cannot, the gap stays closed).
name: moving_gap
solver: rodbot_mpc
duration: 60
replan_rate: 1
path: {type: circle, radius: 2.0, speed: 0.5}
initial_offset: [0.1, -0.1, 0.05]
obstacles:
  - {center: [-1.829, 2.626], radius: 0.25, velocity: [0.0572, -0.0821], stop_at: 7.5}
  - {center: [-0.457, 0.656], radius: 0.25, velocity: [-0.0572, 0.0821], stop_at: 7.5}
robot_radius: 0.25
transient: 5
detour: {enabled: true, margin: 0.22}
