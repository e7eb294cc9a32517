# expect: max_instructions_float64.yaml:11:21: error: 'solver.max_instructions' needs the M4F cost model, which covers the unicycle without rate terms, float32, solver.method ipm_riccati only: give 'solver.max_iterations' instead
name: bad
precision: float64
model: {type: unicycle}
horizon: 4
sample_time: 1.0
weights: {Q: [1, 1, 1000], R: [0, 0]}
constraints:
  input: {v: [0, 1], omega: [-0.39, 0.39]}
solver:
  max_instructions: 2000000
