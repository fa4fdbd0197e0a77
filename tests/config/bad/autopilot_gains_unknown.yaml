# SPDX-License-Identifier: MIT
# An autopilot gain that does not exist (line 12).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {}
  autopilot:
    gains:
      k_yaw_damper: 0.05
faults: []
