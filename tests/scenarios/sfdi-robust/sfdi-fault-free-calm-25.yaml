# SPDX-License-Identifier: MIT
# SFDI, issue 21: a fault-free 600 s flight at 25 m/s, 150 m, in still air (issue 21: false
# alarms at 25 m/s with the observer designed at 30 m/s).
base: ../../../deploy/scenarios/sfdi-robust.yaml
name: sfdi-fault-free-calm-25
duration_s: 600
seed: 12
initial:
  trim: {airspeed_mps: 25.0, altitude_m: 150.0, heading_deg: 0.0}
wind: {}
