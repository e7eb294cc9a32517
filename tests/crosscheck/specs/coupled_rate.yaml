# The coupled rows of coupled_rows.yaml with input-rate terms (and no cross weight: the spec refuses S with
# them). With rate terms a coupled row is C x_k + D u_{k-1} + D Δu_k in the QP (magmpc/linear.h).
# tests/crosscheck/test_coupled_rows.cpp.
name: coupled_rate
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
  rate: [0.05, 0.05]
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
