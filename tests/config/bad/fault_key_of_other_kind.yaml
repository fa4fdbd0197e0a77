# SPDX-License-Identifier: MIT
# angle_deg belongs to stuck, not to floating (line 14).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
faults:
  - {surface: elevator1, angle_deg: 2.0, start_s: 1, end_s: 2}
  - surface: elevator2
    kind: floating
    angle_deg: 3.0
    start_s: 2
