# SPDX-License-Identifier: MIT
# Lock-in-place failures of two of three elevators in the full simulation (6-DOF Rupp
# aircraft, sensor noise of SMAC-FDI Table 1, autopilot for throttle and lateral axes):
# elevator locks at 2.1 deg (2 deg above its trim position 0.107 deg) at 20 s, elevator2 2 deg above trim at 40 s
# (Rupp Eq. 2.2 with a position unknown to the controller; the "stuck" kind puts it there).
# MRAC (reduced design, Eq. 2.73-2.75, theta(0) = theta*) holds the trim pitch attitude.
# Twin: tests/papers/rupp/mrac-jam-autopilot.yaml (the comparison of README "MRAC"); Rupp's
# figures: tests/papers/rupp/mrac-fig*.yaml.
name: mrac-jam-mrac
aircraft: ../aircraft/rupp.yaml
surfaces:
  - {name: elevator2, clone_of: elevator, efficiency: 0.9}
  - {name: elevator3, clone_of: elevator, efficiency: 1.1}
duration_s: 60
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 67.72, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  mrac: {reference: hold, P_m_roots: [-1], Lambda_roots: [-10], reduce_order: 2, Gamma: 0.2, preset: thesis}
  recorder: {rate_divider: 4}
faults:
  - {surface: elevator, kind: stuck, angle_deg: 2.1, start_s: 20}
  - {surface: elevator2, kind: stuck, angle_deg: 2.1, start_s: 40}
