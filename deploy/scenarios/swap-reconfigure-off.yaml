# SPDX-License-Identifier: MIT
# Closing the loop (README "Swapping diagnosers"): elevator1 sticks at 4 deg at 10 s and stays;
# SMAC-FDI (active) isolates it. With components.autopilot.reconfigure the autopilot then
# leaves elevator1 out of the pitch allocation and drives elevator2 alone; the pair
# swap-reconfigure-off / -on differs only in that switch (here: off).
name: swap-reconfigure-off
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 40
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {reconfigure: false}
  recorder: {rate_divider: 4}
faults:
  - {surface: elevator1, kind: stuck, angle_deg: 4.0, start_s: 10}
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    params: {preset: loop, torque_factor: 0.75}
