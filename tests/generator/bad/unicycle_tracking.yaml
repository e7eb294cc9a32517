# expect: unicycle_tracking.yaml:7:11: error: 'tracking' belongs to the linear models: the unicycle always follows its reference (set_reference)
name: bad
model:
  type: unicycle
horizon: 4
sample_time: 1
tracking: true
weights:
  Q: [1, 1, 1]
constraints:
  input:
    v: [0, 1]
    omega: [-0.3, 0.3]
