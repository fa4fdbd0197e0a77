# SPDX-License-Identifier: MIT
# variant.yaml written out without a base: the same scenario.
name: variant
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 60
base_rate_hz: 200
seed: 4
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true, sigma: {gyro_radps: 0.01, accel_mps2: 0.2}}
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  - {surface: aileron1, kind: stuck, angle_deg: 1.0, start_s: 5}
