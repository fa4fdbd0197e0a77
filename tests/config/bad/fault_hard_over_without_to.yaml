# SPDX-License-Identifier: MIT
# A hard-over fault that does not say which limit (line 11).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
faults:
  - surface: aileron1
    kind: hard_over
    start_s: 1
