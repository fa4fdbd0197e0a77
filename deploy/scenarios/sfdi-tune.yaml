# SPDX-License-Identifier: MIT
# SFDI threshold tuning (Sec. 5.1, Eq. 10): a fault-free 1800 s flight with turbulence, noise and
# model uncertainty, without weights (L = 1). `fdisim sfdi-tune` runs it with seeds 1000, 1001, ...
# and writes deploy/sfdi/weights.txt.
name: sfdi-tune
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 1800
base_rate_hz: 200
seed: 1000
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
  - {name: sfdi, kind: sfdi, params: {variant: kfi, model_uncertainty: 0.05}}
