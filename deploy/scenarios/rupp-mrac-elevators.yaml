# SPDX-License-Identifier: MIT
# Rupp sec. 2.3 / 5.2: three redundant elevators with efficiencies 1.0, 0.9 and 1.1
# (Eq. 2.63: B columns 153.153, 137.838, 168.468 = 1 : 0.9 : 1.1), at the MRAC set point of
# Eq. 2.63 (u = 67.72 m/s). elevator2 locks in place at 20 s (Rupp Eq. 2.2, position unknown
# to the controller); the others keep the aircraft level (today's autopilot allocation; the
# MRAC component will drive the group).
name: rupp-mrac-elevators
aircraft: ../aircraft/rupp.yaml
surfaces:                      # appended to the aircraft's surfaces (docs/SCENARIO.md)
  - {name: elevator2, clone_of: elevator, efficiency: 0.9}
  - {name: elevator3, clone_of: elevator, efficiency: 1.1}
duration_s: 60
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 67.72, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  - {surface: elevator2, kind: lock_in_place, start_s: 20}
