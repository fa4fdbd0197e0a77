# SPDX-License-Identifier: MIT
# 5 deg/s bias step on q. SFDI Table 4 row in simulation: light Dryden turbulence, SMAC-FDI Table 1 sensor noise,
# 5 % derivative error in the diagnoser's model; the fault from 60 s (the observer is armed
# after 10 s). Paper's flight-data delay for this row: 1.1 s.
name: sfdi-table4-q-step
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
  - {sensor: q, kind: bias, value: 5.0, start_s: 60}
diagnosers:
  - {name: sfdi, kind: sfdi, params: {variant: kfi, weights: ../sfdi/weights.txt, model_uncertainty: 0.05}}
