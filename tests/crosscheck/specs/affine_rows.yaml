# An ltv model with every part of the linear problem the bead does not use: an affine term set at run time,
# input-rate terms, a hard state group on some stages, a hard and a soft input group (with rate terms the
# input groups are state rows on the input in force), tracking of both references, and weights set at run time.
name: affine_rows
precision: float64
model:
  type: ltv
  nx: 3
  nu: 2
  affine: true
horizon: 8
sample_time: 0.1
tracking: true
weights:
  Q: [2, 1, 0.5]
  R: [0.1, 0.2]
  P: [4, 2, 1]
  rate: [0.05, 0.05]
  run_time: true       # set_weights: the test draws new Q, R, P for every instance
constraints:
  input:
    lower: [-2, -2]
    upper: [2, 2]
  input_rate:
    lower: [-10, -10]
    upper: [10, 10]
  state:
    lower: [-5, -5, -5]
    upper: [5, 5, 5]
  rows:
    - name: wall         # x_0 + x_1 ≤ 1 on x_2..x_6
      C: [[1, 1, 0]]
      upper: [1]
      stages: [2, 6]
    - name: supply       # u_0 + u_1 within [-1.5, 1.5], hard
      D: [[1, 1]]
      lower: [-1.5]
      upper: [1.5]
    - name: balance      # u_0 − u_1 ≤ 0.5 on u_1..u_7, soft
      D: [[1, -1]]
      upper: [0.5]
      stages: [1, 7]
      soft:
        weight: 3
