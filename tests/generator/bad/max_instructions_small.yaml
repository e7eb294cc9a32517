# expect: max_instructions_small.yaml:11:21: error: 'solver.max_instructions' 200000 does not cover one iteration and the polish: the cost model's bound for that is 1186000 instructions on the M4F
name: bad
precision: float32
model: {type: unicycle}
horizon: 4
sample_time: 1.0
weights: {Q: [1, 1, 1000], R: [0, 0]}
constraints:
  input: {v: [0, 1], omega: [-0.39, 0.39]}
solver:
  max_instructions: 200000
