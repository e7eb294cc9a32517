# The MFG-100 from its measured maps (data dir: the calibration folder), float64, mode field.
name: mfg100_fo_f64
precision: float64
coils:
  count: 8
  model:
    type: grid
    files: [coil0.txt, coil1.txt, coil2.txt, coil3.txt, coil4.txt, coil5.txt, coil6.txt, coil7.txt]
  current_limit: 8
  mapping: {mode: field}
  rolling:
    field: 0.01
    perimeter: 220e-6
    slip: 0.8
    step_out: {frequency: 10, field: 0.01}
    frequency_margin: 0.9
