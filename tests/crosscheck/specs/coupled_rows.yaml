# Rows that couple x_k and u_k and a cross weight S (magmpc/qp/cross.h): an affine ltv model tracking both
# references, with a hard coupled group on both sides (a velocity-dependent input limit), a soft coupled group on
# some stages, an input group and a state group beside them. tests/crosscheck/test_coupled_rows.cpp.
name: coupled_rows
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
  R: [0.4, 0.3]
  P: [4, 2, 1]
  S: [[0.3, 0], [0, -0.2], [0.1, 0.1]]   # [[Q, S], [Sᵀ, R]] ⪰ 0
  run_time: true       # set_weights: the test draws Q, R, S and P for every instance
constraints:
  input:
    lower: [-2, -2]
    upper: [2, 2]
  state:
    lower: [-5, -5, -5]
    upper: [5, 5, 5]
  rows:
    - name: limit        # |u_0 − 0.5 x_2| ≤ 1 on u_0..u_7: the input's reach depends on the state, hard
      C: [[0, 0, -0.5]]
      D: [[1, 0]]
      lower: [-1]
      upper: [1]
    - name: power        # x_0 + u_1 ≤ 0.8 on u_0..u_5, soft
      C: [[1, 0, 0]]
      D: [[0, 1]]
      upper: [0.8]
      stages: [0, 5]
      soft:
        weight: 2
    - name: wall         # x_0 + x_1 ≤ 1.5 on x_2..x_8
      C: [[1, 1, 0]]
      upper: [1.5]
      stages: [2, 8]
    - name: supply       # u_0 + u_1 within [-2.5, 2.5]
      D: [[1, 1]]
      lower: [-2.5]
      upper: [2.5]
