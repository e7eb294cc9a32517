# expect: ellipsoid_soft.yaml:16:7: error: 'constraints.terminal.soft' is not available for an ellipsoid (only hard ellipsoids are verified against the reference solver): use a box, or a hard ellipsoid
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
  terminal:
    type: ellipsoid
    alpha: 1
    soft:
      weight: 10
