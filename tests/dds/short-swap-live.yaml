# SPDX-License-Identifier: MIT
# For the live `fdisim ctl` test: SMAC-FDI active, EMMAE a shadow from the start, elevator1
# stuck over [6, 14] s of 16 s; the test swaps them while the launched run goes on.
name: short-swap-live
aircraft: ../../deploy/aircraft/smac-fdi.yaml
duration_s: 16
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
  - {surface: elevator1, kind: stuck, angle_deg: 2.0, start_s: 6, end_s: 14}
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    params: {preset: loop, torque_factor: 0.75}
  - name: emmae
    kind: emmae
    rate_hz: 50
    params: {preset: paper, actuators: [aileron1, aileron2, elevator1, elevator2, rudder]}
