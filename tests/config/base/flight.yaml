# SPDX-License-Identifier: MIT
# A whole scenario, the base of the files beside it (tests/config/test_scenario_base.cpp).
name: flight
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 60
base_rate_hz: 200
seed: 3
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true, sigma: {gyro_radps: 0.01}}
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  - {surface: elevator1, kind: stuck, angle_deg: 2.0, start_s: 10}
  - {surface: rudder, kind: floating, start_s: 20}
