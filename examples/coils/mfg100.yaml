# The MFG-100 8-coil field generator (MagnetbotiX; the system class the RodBot was driven with), from its
# measured unit-current field maps. Generate with the calibration folder as data dir:
#   magmpc generate examples/coils/mfg100.yaml -o OUT --data-dir ../shared/calibration/mfg-100
name: mfg100
precision: float32
coils:
  count: 8
  model:
    type: grid
    files: [coil0.txt, coil1.txt, coil2.txt, coil3.txt, coil4.txt, coil5.txt, coil6.txt, coil7.txt]
    degree: auto            # chosen by the held-out error of the fit (reported in mfg100.json)
  current_limit: 8          # A per coil
  mapping:
    mode: field_zero_gradient   # 3 field + 5 gradient rows: the rolling robot is not pulled
  tick_rate: 100            # Hz, the field update of the paper
  fault_ramp_time: 0.1      # s from full current to zero on a fault
  rolling:
    field: 0.01             # B0 [T] requested; reduced where the coils cannot hold it over a turn
    perimeter: 220e-6       # m: the 50 x 60 µm cross-section of the RodBot
    slip: 0.8               # η: speed = η · perimeter · f
    step_out: {frequency: 10, field: 0.01}   # Hz at T: scales with the field actually held
    frequency_margin: 0.9
