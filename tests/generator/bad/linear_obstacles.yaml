# expect: linear_obstacles.yaml:13:5: error: 'constraints.obstacles' belongs to the unicycle model (a linear model has 'input', 'state' and 'terminal')
name: bad
model:
  type: lti
  A: [[1]]
  B: [[1]]
horizon: 10
sample_time: 0.1
weights:
  Q: [1]
constraints:
  obstacles:
    max: 1
