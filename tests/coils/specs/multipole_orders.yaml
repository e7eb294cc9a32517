# The synthetic calibration of tests/coils/data/multipole_orders.yaml (orders 1..3, A and B terms, an offset).
name: multipole_orders
precision: float32
coils:
  count: 3
  model: {type: mpem, file: multipole_orders.yaml}
  current_limit: 8
  mapping: {mode: field}
  rolling: {field: 0.01, step_out: {frequency: 10, field: 0.01}}
