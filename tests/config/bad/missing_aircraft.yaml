# SPDX-License-Identifier: MIT
# An aircraft file that does not exist (line 4).
name: bad
aircraft: no-such-aircraft.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
  sensors: {noise: true}
faults: []
