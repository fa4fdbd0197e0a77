# SPDX-License-Identifier: MIT
# A fault kind that does not exist (line 12).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
faults:
  - {surface: elevator1, kind: stuck, angle_deg: 2.0, start_s: 1, end_s: 2}
  - {surface: rudder, kind: jammed, start_s: 2}
