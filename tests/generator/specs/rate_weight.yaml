# A float64 unicycle spec with a rate weight and no rate box (float32 would refuse it): the open sides of the
# rate rows stay open (tests/generator/test_rate_api.cpp).
name: rate_weight_f64
precision: float64
length_unit: mm
model:
  type: unicycle
horizon: 4
sample_time: 1.0
weights:
  Q: [1, 1, 1000]
  R: [0, 0]
  P: [1, 1, 1000]
  rate: [2, 20]
constraints:
  input:
    v: [0, 1]
    omega: [-0.39269908169872414, 0.39269908169872414]
  turning:
    kappa: 2
