# SPDX-License-Identifier: MIT
# A base rate whose period is not a whole number of ns (line 6).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 300
seed: 1
components:
  plant: {substeps: 1}
  sensors: {noise: true}
faults: []
