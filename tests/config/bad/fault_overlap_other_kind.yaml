# SPDX-License-Identifier: MIT
# Floating and loss of effectiveness at once on aileron1 (line 12 overlaps line 11).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
faults:
  - {surface: aileron1, kind: floating, start_s: 1, end_s: 5}
  - {surface: aileron1, kind: loss_of_effectiveness, factor: 0.5, start_s: 4.995, end_s: 8}
