# expect: unicycle_huge_horizon.yaml:5:10: error: 'horizon' must be 1..500 (is 99999999999999999999)
name: bad
precision: float32
model: {type: unicycle}
horizon: 99999999999999999999
sample_time: 1.0
weights: {Q: [1, 1, 1000], R: [0, 0]}
constraints:
  input: {v: [0, 1], omega: [-0.39, 0.39]}
  obstacles: {max: 2, robot_radius: 0.25}
