# expect: unicycle_negative_obstacles.yaml:10:20: error: 'constraints.obstacles.max' must be 0..64 (is -1)
name: bad
precision: float32
model: {type: unicycle}
horizon: 4
sample_time: 1.0
weights: {Q: [1, 1, 1000], R: [0, 0]}
constraints:
  input: {v: [0, 1], omega: [-0.39, 0.39]}
  obstacles: {max: -1, robot_radius: 0.25}
