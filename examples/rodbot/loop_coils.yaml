# Loop following with the field made by the generated MFG-100 coil mapping (examples/coils/mfg100.yaml):
# every 10 ms the rolling field is mapped to 8 coil currents at the robot position, and the amplitude the
# coils can hold there sets the step-out frequency the robot sees. Needs the shared MFG-100 data.
name: loop_coils
solver: rodbot_mpc
duration: 120
replan_rate: 1
path: {type: limacon, a: 2.5, b: 1.5, speed: 0.5}
initial_offset: [0.2, -0.2, 0.1]
robot_radius: 0.25
transient: 10
# Disturbances: the harsher plant of docs/simulation.md (slip 0.7 ± 20 % in patches vs the controller's 0.8,
# heading lag 0.2 s and drift, step-out at 80 %, vision 30 Hz with noise, latency, lost frames and outliers).
coils: true
