# SPDX-License-Identifier: MIT
# A negative duration (line 5).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: -5
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
  sensors: {noise: true}
faults: []
