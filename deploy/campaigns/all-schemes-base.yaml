# SPDX-License-Identifier: MIT
# Base flight of the all-schemes campaign (all-schemes.yaml): the SMAC-FDI aircraft at 30 m/s in
# light turbulence with every scheme that flies on it side by side. The campaign replaces the
# faults, the seed, the turbulence intensity and the SFDI model error per run.
name: all-schemes-base
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 30
base_rate_hz: 200
seed: 1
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
  - {surface: aileron1, kind: stuck, angle_deg: 3.0, start_s: 15}
diagnosers:
  - {name: smac, kind: smac_fdi, rate_hz: 50, params: {preset: loop, torque_factor: 0.75}}
  # SMAC-FDI again with its turbulence option, the normalised detector (README "SMAC-FDI";
  # it learns the fault-free spread over its first 10 s; the faults start at 12-18 s).
  - name: smac_norm
    kind: smac_fdi
    rate_hz: 50
    params: {preset: loop, torque_factor: 0.75, normalized: true, norm_threshold: 6.5, arm_s: 10}
  - {name: sfdi, kind: sfdi, params: {preset: project, variant: kfi, weights: ../sfdi/weights.txt, model_uncertainty: 0.05}}
  - name: mmae
    kind: mmae
    rate_hz: 200
    params: {preset: paper, actuators: [aileron1, aileron2, elevator1, elevator2, rudder], sensors: [p, q, r]}
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {preset: paper, actuators: [aileron1, aileron2, elevator1, elevator2, rudder], sensors: [p, q, r]}
