# expect: unicycle_integer_underflow.yaml:10:20: error: 'constraints.obstacles.max' = 1e-999 underflows (the smallest magnitude is 1.17549e-38): write 0 if zero is meant
name: bad
precision: float32
model: {type: unicycle}
horizon: 4
sample_time: 1.0
weights: {Q: [1, 1, 1000], R: [0, 0]}
constraints:
  input: {v: [0, 1], omega: [-0.39, 0.39]}
  obstacles: {max: 1e-999, robot_radius: 0.25}
