# SPDX-License-Identifier: MIT
# A fault that ends when it starts (line 15).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
  sensors: {noise: true}
faults:
  - surface: elevator1
    angle_deg: 2.0
    start_s: 5
    end_s: 5
