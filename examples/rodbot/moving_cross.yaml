# Obstacles crossing the path (issue 30): the 2 mm circle at 0.5 mm/s of obstacle.yaml, and two obstacles of
# radius 0.25 mm that come into view and cross it at constant velocity, 30° off the radial direction: one at
# 0.5 mm/s, in view from 7 s, on the path where the reference is at 12 s; one at 0.1 mm/s, in view from 15 s,
# on the path where the reference is at 40 s. The first goes on through the circle and crosses it again. The
# vision PC tracks both from the camera's frames (tracker:, docs/simulation.md); the board's half-spaces are at
# their predicted positions, and the detour is replanned online as the predictions change.
name: moving_cross
solver: rodbot_mpc
duration: 60
replan_rate: 1
path: {type: circle, radius: 2.0, speed: 0.5}
initial_offset: [0.1, -0.1, 0.05]
obstacles:
  - {center: [-0.65, 4.3], radius: 0.25, velocity: [0.1864, -0.464], appear_at: 7}
  - {center: [-3.315, 2.815], radius: 0.25, velocity: [0.0891, -0.0455], appear_at: 15}
robot_radius: 0.25
transient: 5
detour: {enabled: true, margin: 0.22}
