# SPDX-License-Identifier: MIT
# A misspelt top-level key (line 8).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
descripton: a typo of a key nobody knows
components:
  plant: {substeps: 1}
  sensors: {noise: true}
faults: []
