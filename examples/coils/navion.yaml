# Navion (3 coils, a large workspace; 3 coils cannot also zero the 5 gradient entries, so the mapping is field-only), from its MPEM calibration (../shared/calibration/mpem/README.md: multipole sources per coil,
# b = −∇ψ). The on-board model is the calibration's sources themselves. Generate with the folder as data dir:
#   magmpc generate examples/coils/navion.yaml -o OUT --data-dir ../shared/calibration/mpem
# The current limit is an assumption (the calibration does not state one): set your amplifiers'.
name: navion
precision: float32
coils:
  count: 3
  model:
    type: mpem
    file: Navion_2_Calibration_24-02-2020.yaml
  current_limit: 60          # A per coil (assumed)
  mapping:
    mode: field
  tick_rate: 100
  fault_ramp_time: 0.1
  rolling:
    field: 0.02
    perimeter: 220e-6
    slip: 0.8
    step_out: {frequency: 10, field: 0.02}
    frequency_margin: 0.9
