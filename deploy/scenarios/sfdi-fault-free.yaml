# SPDX-License-Identifier: MIT
# SFDI fault-free flight of the paper's length (1800 s) with light Dryden turbulence, noise
# and model uncertainty: the tuned weights must give zero false alarms. Seed 42: not a tuning seed.
name: sfdi-fault-free
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 1800
base_rate_hz: 200
seed: 42
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  recorder: {rate_divider: 4}
wind:
  dryden: {intensity: light}
faults: []
diagnosers:
  - {name: sfdi, kind: sfdi, params: {variant: kfi, weights: ../sfdi/weights.txt, model_uncertainty: 0.05}}
