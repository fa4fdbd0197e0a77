# SPDX-License-Identifier: MIT
# Lock-in-place failures of two of three elevators in the full simulation (6-DOF Rupp
# aircraft, sensor noise of SMAC-FDI Table 1, autopilot for throttle and lateral axes):
# elevator locks at 2.1 deg (2 deg above its trim position 0.107 deg) at 20 s, elevator2 2 deg
# above trim at 40 s (Rupp Eq. 2.2 with a position unknown to the controller; the "stuck" kind
# puts it there). The plain-autopilot twin of deploy/scenarios/mrac-jam-mrac.yaml: the autopilot
# allocates the pitch demand over the three elevators (no reconfiguration beyond its
# integrators), same failures, same noise (the comparison of README "MRAC").
base: rupp-mrac-elevators.yaml
name: mrac-jam-autopilot
faults:
  - {surface: elevator, kind: stuck, angle_deg: 2.1, start_s: 20}
  - {surface: elevator2, kind: stuck, angle_deg: 2.1, start_s: 40}
