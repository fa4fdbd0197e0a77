# SPDX-License-Identifier: MIT
# A fault cannot start before the run (line 13).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
faults:
  - surface: rudder
    kind: floating
    start_s: -1
