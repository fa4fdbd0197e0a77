# SPDX-License-Identifier: MIT
# SFDI fault-free flight of the paper's length (1800 s) with light Dryden turbulence, noise
# and model uncertainty: the tuned weights must give zero false alarms. Seed 42: not a tuning seed.
# The observer (KFI, deploy/sfdi/weights.txt, 5 % model error) and this flight are the base of
# the tuning flight (deploy/sfdi/sfdi-tune.yaml) and of the SFDI Table 4 rows
# (tests/papers/sfdi-observer/), so that all fly the observer as deployed.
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
# weights: relative to this file. The resolved scenario keeps the params as written, so this
# text is part of the run id of every file on this one: keep it, and this file, where they are.
diagnosers:
  - {name: sfdi, kind: sfdi, params: {preset: project, variant: kfi, weights: ../sfdi/weights.txt, model_uncertainty: 0.05}}
