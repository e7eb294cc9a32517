# Sequence L's bead (examples/linear/bead_track.yaml) regulated in float32 with rows coupling x_k and u_k and a
# cross weight S, for the harness's families on the host and on the M4F: a thrust limit that depends on the
# velocity, |a − 4 v| ≤ 6 per axis (hard), and a soft look-ahead wall p_x + 0.1 a_x ≤ 2.
name: coupled_bead_f32
precision: float32
model:
  type: lti
  A: [[1, 0, 0.04423984338571902, 0],
      [0, 1, 0, 0.04423984338571902],
      [0, 0, 0.7788007830714049, 0],
      [0, 0, 0, 0.7788007830714049]]
  B: [[0.001152031322856196, 0],
      [0, 0.001152031322856196],
      [0.04423984338571902, 0],
      [0, 0.04423984338571902]]
horizon: 10
sample_time: 0.05
weights:
  Q: [10, 10, 0.1, 0.1]
  R: [0.01, 0.01]
  P: riccati
  S: [[0, 0], [0, 0], [0.02, 0], [0, 0.02]]   # [[Q, S], [Sᵀ, R]] ⪰ 0: 0.02² < 0.1 · 0.01
constraints:
  input:
    lower: [-8, -8]
    upper: [8, 8]
  state:
    lower: [-5, -5, -1, -1]
    upper: [5, 5, 1, 1]
  rows:
    - name: thrust
      C: [[0, 0, -4, 0], [0, 0, 0, -4]]
      D: [[1, 0], [0, 1]]
      lower: [-6, -6]
      upper: [6, 6]
    - name: look_ahead
      C: [[1, 0, 0, 0]]
      D: [[0.1, 0]]
      upper: [2]
      soft:
        weight: 5
