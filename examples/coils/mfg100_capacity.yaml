# The MFG-100 asked for far more rotating field than it can hold (0.2 T), so that the amplitude the rolling
# field keeps over a whole turn is the system's capacity at each position and heading (mfg100_capacity).
name: mfg100_capacity
precision: float64
coils:
  count: 8
  model:
    type: grid
    files: [coil0.txt, coil1.txt, coil2.txt, coil3.txt, coil4.txt, coil5.txt, coil6.txt, coil7.txt]
  current_limit: 8
  mapping: {mode: field_zero_gradient}
  rolling:
    field: 0.2
    step_out: {frequency: 10, field: 0.2}
