# expect: unicycle_weight_overflow.yaml:7:18: error: 'weights.Q[1]' = 1e999 is out of range (the largest magnitude is 3.40282e+38)
name: bad
precision: float32
model: {type: unicycle}
horizon: 4
sample_time: 1.0
weights: {Q: [1, 1e999, 1000], R: [0, 0]}
constraints:
  input: {v: [0, 1], omega: [-0.39, 0.39]}
  obstacles: {max: 2, robot_radius: 0.25}
