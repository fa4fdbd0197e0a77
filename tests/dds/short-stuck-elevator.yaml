# SPDX-License-Identifier: MIT
# deploy/scenarios/stuck-elevator.yaml shortened: elevator1 stuck at 2 deg over [5, 15] s of 20 s.
name: short-stuck-elevator
aircraft: ../../deploy/aircraft/smac-fdi.yaml
duration_s: 20
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  - {surface: elevator1, kind: stuck, angle_deg: 2.0, start_s: 5, end_s: 15}
