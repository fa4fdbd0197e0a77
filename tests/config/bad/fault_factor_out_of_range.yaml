# SPDX-License-Identifier: MIT
# A factor of 1 is no loss at all (line 14).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
faults:
  - surface: aileron2
    kind: loss_of_effectiveness
    start_s: 1
    factor: 1.0
