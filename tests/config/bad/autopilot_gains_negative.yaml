# SPDX-License-Identifier: MIT
# A negative autopilot gain (line 12).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {}
  autopilot:
    gains:
      k_lateral_accel: -0.02
faults: []
