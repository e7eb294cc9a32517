# expect: linear_rows_terminal_input.yaml:21:15: error: 'constraints.rows[0].stages: terminal' is for a group on the state (C): an input has no terminal stage
name: bad
model:
  type: lti
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
horizon: 10
sample_time: 0.1
tracking: true
weights:
  Q: [1, 1]
  R: [0.1]
constraints:
  input:
    lower: [-1]
    upper: [1]
  rows:
    - name: force
      D: [[1]]
      upper: [1]
      stages: terminal
