# SPDX-License-Identifier: MIT
# No RK4 substeps (line 9).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 0}
faults: []
