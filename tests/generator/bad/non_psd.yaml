# expect: non_psd.yaml:9:6: error: 'weights.Q' is not positive semidefinite
name: bad
precision: float64
model:
  type: unicycle
horizon: 4
sample_time: 1.0
weights:
  Q: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]
constraints:
  input:
    v: [0, 1]
    omega: [-0.4, 0.4]