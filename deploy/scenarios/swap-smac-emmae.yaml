# SPDX-License-Identifier: MIT
# Swapping diagnosers (README "Swapping diagnosers"): SMAC-FDI is active from the start, EMMAE
# joins as a shadow at 8 s, takes over at 12 s and hands back at 24 s; the aircraft is the
# SMAC-FDI paper's, elevator1 sticks at 2 deg over [14, 22] s.
name: swap-smac-emmae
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
faults:
  - {surface: elevator1, kind: stuck, angle_deg: 2.0, start_s: 14, end_s: 22}
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    params: {preset: loop, torque_factor: 0.75}
  - name: emmae
    kind: emmae
    rate_hz: 50
    params: {preset: paper, actuators: [aileron1, aileron2, elevator1, elevator2, rudder]}
active_diagnoser: smac
diagnoser_changes:
  - {at_s: 8, add: emmae}
  - {at_s: 12, activate: emmae}
  - {at_s: 24, activate: smac}
