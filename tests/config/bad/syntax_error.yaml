# SPDX-License-Identifier: MIT
# An unterminated flow sequence (line 10, reported where the parser gives up).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {}
  sensors: {noise: true}
faults: [{surface: rudder, angle_deg: 1, start_s: 1}
