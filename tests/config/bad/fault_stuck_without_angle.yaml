# SPDX-License-Identifier: MIT
# A stuck fault needs its angle (line 11).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
faults:
  - {surface: rudder, kind: stuck, start_s: 2}
