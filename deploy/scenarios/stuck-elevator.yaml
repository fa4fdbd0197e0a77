# SPDX-License-Identifier: MIT
# The default flight with elevator1 stuck at 2 deg over [60, 240] s: the other surfaces
# must compensate (what SMAC-FDI's isolation relies on).
name: stuck-elevator
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 300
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
  - {surface: elevator1, kind: stuck, angle_deg: 2.0, start_s: 60, end_s: 240}
