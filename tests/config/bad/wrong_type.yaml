# SPDX-License-Identifier: MIT
# A boolean that is not one (line 12).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {}
  sensors:
    rate_divider: 1
    noise: yes please
faults: []
