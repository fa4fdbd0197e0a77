# SPDX-License-Identifier: MIT
# SFDI air-data fault: a 3 deg bias step on beta from 60 s, with turbulence, noise and
# model uncertainty (no row in Table 4).
name: sfdi-airdata-beta-step
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 90
base_rate_hz: 200
seed: 7
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  recorder: {rate_divider: 4}
wind:
  dryden: {intensity: light}
faults:
  - {sensor: beta, kind: bias, value: 3.0, start_s: 60}
diagnosers:
  - {name: sfdi, kind: sfdi, params: {variant: kfi, weights: ../sfdi/weights.txt, model_uncertainty: 0.05}}
