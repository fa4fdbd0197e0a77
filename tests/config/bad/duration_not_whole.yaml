# SPDX-License-Identifier: MIT
# A duration that is not a whole number of 5 ms steps (line 5).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10.0001
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
  sensors: {noise: true}
faults: []
