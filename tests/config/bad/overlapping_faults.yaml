# SPDX-License-Identifier: MIT
# Two faults on elevator1 at once (line 14 overlaps line 12).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
  sensors: {noise: true}
faults:
  - {surface: elevator1, angle_deg: 2.0, start_s: 1, end_s: 5}
  - {surface: rudder, angle_deg: 1.0, start_s: 2, end_s: 6}
  - {surface: elevator1, angle_deg: -2.0, start_s: 4}
