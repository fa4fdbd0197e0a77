# SPDX-License-Identifier: MIT
# A negative noise standard deviation (line 13).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {}
  sensors:
    noise: true
    sigma:
      gyro_radps: -0.08
faults: []
