# SPDX-License-Identifier: MIT
# Loss of effectiveness without its factor (line 11).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
faults:
  - {surface: aileron2, kind: loss_of_effectiveness, start_s: 1, end_s: 3}
