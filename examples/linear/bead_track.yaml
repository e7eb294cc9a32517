# Sequence L of the benchmark (shared BENCHMARK.md): a planar magnetic bead in a viscous fluid, per axis
# p̈ = −(c/m) ṗ + a with c/m = 5 s⁻¹, tracking a square path inside a diamond. States (p_x, p_y, v_x, v_y)
# [mm, mm/s], inputs (a_x, a_y) [mm/s²]; A, B the exact zero-order-hold discretisation at T = 0.05 s:
#   e = exp(−5 T), v⁺ = e v + (1 − e)/5 a, p⁺ = p + (1 − e)/5 v + (T/5 − (1 − e)/25) a.
# Q, R and P are the benchmark's, in the generator's ½ xᵀQx convention: with them the certified sequence has
# the benchmark prototype's active-set statistics exactly (BENCHMARKS.md, sequence L).
name: bead_track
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
horizon: 20
sample_time: 0.05
tracking: true          # set_reference: the square's positions and the sides' velocities, u_r = 0
weights:
  Q: [10, 10, 0.1, 0.1]
  R: [1e-3, 1e-3]
  P: [10, 10, 0.1, 0.1]
constraints:
  input:                # |a| ≤ 8 mm/s²: the top steady speed is 8/5 = 1.6 mm/s
    lower: [-8, -8]
    upper: [8, 8]
  state:                # |v| ≤ 1 mm/s: the square's 1.2 mm/s side cannot be followed
    lower: [-.inf, -.inf, -1, -1]
    upper: [.inf, .inf, 1, 1]
  rows:
    - name: diamond     # |p_x| + |p_y| ≤ 3 mm; the square's corners lie outside it
      C: [[1, 1, 0, 0], [1, -1, 0, 0], [-1, 1, 0, 0], [-1, -1, 0, 0]]
      upper: [3, 3, 3, 3]
      soft:
        weight: 5       # the exact penalty 5 · dist
solver:
  max_iterations: 60
