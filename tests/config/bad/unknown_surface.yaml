# SPDX-License-Identifier: MIT
# A fault on a surface the aircraft does not have (line 12).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
  sensors: {noise: true}
faults:
  - {surface: elevator3, kind: stuck, angle_deg: 2.0, start_s: 1}
