# An ltv model whose terminal weight is the Riccati solution of its nominal dynamics (`model.nominal`): the
# A_k, B_k set at run time vary about them. States and inputs as examples/linear/lateral_ltv.yaml's.
name: ltv_riccati
precision: float64
model:
  type: ltv
  nx: 3
  nu: 2
  nominal:
    A: [[1, 0.2, 0.02], [0, 1, 0.2], [0, 0, 0.9]]
    B: [[0, 0.2], [0, 0], [0.2, 0]]
horizon: 10
sample_time: 0.2
weights:
  Q: [[1, 0.1, 0], [0.1, 2, 0], [0, 0, 0.1]]
  R: [0.01, 0.01]
  P: riccati
constraints:
  input:
    lower: [-0.5, -0.2]
    upper: [0.5, 0.2]
  state:
    lower: [-1, -0.6, -.inf]
    upper: [1, 0.6, .inf]
