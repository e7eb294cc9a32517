# expect: unicycle_float32_overflow.yaml:9:18: error: 'constraints.input.v[1]' = 1e39 is out of range (the largest magnitude is 3.40282e+38)
name: bad
precision: float32
model: {type: unicycle}
horizon: 4
sample_time: 1.0
weights: {Q: [1, 1, 1000], R: [0, 0]}
constraints:
  input: {v: [0, 1e39], omega: [-0.39, 0.39]}
  obstacles: {max: 2, robot_radius: 0.25}
