# SPDX-License-Identifier: MIT
# A misspelt key inside a component (line 10).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {}
  sensors: {nosie: false}
faults: []
