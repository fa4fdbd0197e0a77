# SPDX-License-Identifier: MIT
# smac-fdi-wind.yaml with the normalised detector (not in the paper; README "SMAC-FDI"):
# the paper's Sec. 4 faults in the turbulence below.
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp. README "SMAC-FDI".
name: smac-fdi-wind-normalized
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 300
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}   # Table 1
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  - {surface: aileron1, kind: stuck, angle_deg: 1.0, start_s: 10, end_s: 40}
  - {surface: aileron2, kind: stuck, angle_deg: 1.0, start_s: 70, end_s: 100}
  - {surface: rudder, kind: stuck, angle_deg: -1.0, start_s: 130, end_s: 160}
  - {surface: elevator1, kind: stuck, angle_deg: 2.0, start_s: 190, end_s: 220}
  - {surface: elevator2, kind: stuck, angle_deg: 2.0, start_s: 250, end_s: 280}
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    # Normalised detector (README, SMAC-FDI): each axis's LP1 residual in units of its own
    # running fault-free spread, so that the roll turbulence does not hide a pitch bias;
    # Gamma2 (about 2.4 without a fault) against 6.5; 10 s to learn the flight condition.
    params: {torque_factor: 0.75, normalized: true, norm_threshold: 6.5, arm_s: 10}
# Sec. 4's wind: "a Dryden wind model ... gusts with velocities up to 25 % of the cruising
# speed" (7.5 m/s). Read as turbulence whose 3-sigma is 7.5 m/s on u and v: W20 = 18.1 m/s
# gives sigma_u = sigma_v = 2.5 m/s, sigma_w = 1.81 m/s at 100 m (docs/SCENARIO.md, wind).
wind:
  dryden: {wind_speed_20ft_mps: 18.1}
