# expect: lti_riccati_marginal_mode.yaml:13:6: error: 'weights.P: riccati': (A, B) is not stabilisable: B cannot steer the mode at eigenvalue 1
# fuzzer (fuzz_spec): a mode at λ = 1 that B cannot reach ran the Riccati iteration to its 200 000-step cap
name: bad
model:
  type: lti
  A: [[0, 0.1], [0, 1]]
  B: [[0.005], [0]]
horizon: 20
sample_time: 0.1
weights:
  Q: [0, 0.1]
  R: [0.01]
  P: riccati
