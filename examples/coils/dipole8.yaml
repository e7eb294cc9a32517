# An OctoMag-like system of 8 point dipoles (no calibration data needed): 4 in the workspace plane at 50 mm,
# 4 below at 40 mm radius, 40 mm down, all pointing at the centre; about 1.5 mT/A each at the centre. The
# firmware can be built for it instead of the MFG-100: -DMAGMPC_FIRMWARE_COILS_SPEC=examples/coils/dipole8.yaml
name: dipole8
precision: float32
coils:
  count: 8
  model:
    type: dipole
    dipoles:
      - {position: [0.05, 0, 0], moment: [-9.4e-08, 0, 0]}
      - {position: [0, 0.05, 0], moment: [0, -9.4e-08, 0]}
      - {position: [-0.05, 0, 0], moment: [9.4e-08, 0, 0]}
      - {position: [0, -0.05, 0], moment: [0, 9.4e-08, 0]}
      - {position: [0.0282843, 0.0282843, -0.04], moment: [-6.8e-08, -6.8e-08, 9.61665e-08]}
      - {position: [-0.0282843, 0.0282843, -0.04], moment: [6.8e-08, -6.8e-08, 9.61665e-08]}
      - {position: [-0.0282843, -0.0282843, -0.04], moment: [6.8e-08, 6.8e-08, 9.61665e-08]}
      - {position: [0.0282843, -0.0282843, -0.04], moment: [-6.8e-08, 6.8e-08, 9.61665e-08]}
  current_limit: 8
  workspace: {min: [-0.005, -0.005, -0.002], max: [0.005, 0.005, 0.002]}
  mapping: {mode: field_zero_gradient}
  tick_rate: 100
  fault_ramp_time: 0.1
  rolling:
    field: 0.015
    perimeter: 220e-6
    slip: 0.8
    step_out: {frequency: 10, field: 0.02}
    frequency_margin: 0.9
