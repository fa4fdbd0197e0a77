# SPDX-License-Identifier: MIT
# A component this version does not have (line 10).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {}
  smac-fdi: {rate_divider: 4}
faults: []
