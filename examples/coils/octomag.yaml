# OctoMag (8 coils on a hemisphere; the MFG-100's predecessor), from its MPEM calibration (../shared/calibration/mpem/README.md: multipole sources per coil,
# b = −∇ψ). The on-board model is the calibration's sources themselves. Generate with the folder as data dir:
#   magmpc generate examples/coils/octomag.yaml -o OUT --data-dir ../shared/calibration/mpem
# The current limit is an assumption (the calibration does not state one): set your amplifiers'.
name: octomag
precision: float32
coils:
  count: 8
  model:
    type: mpem
    file: OctoMag_Calibration.yaml
  current_limit: 8          # A per coil (assumed)
  mapping:
    mode: field_zero_gradient
  tick_rate: 100
  fault_ramp_time: 0.1
  rolling:
    field: 0.01
    perimeter: 220e-6
    slip: 0.8
    step_out: {frequency: 10, field: 0.01}
    frequency_margin: 0.9
