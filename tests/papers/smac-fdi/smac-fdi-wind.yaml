# SPDX-License-Identifier: MIT
# SMAC-FDI (Ducard 2015) section 4 in wind: smac-fdi-paper-default-loop.yaml (30 m/s, Table 1
# noise, 50 Hz diagnoser, torques x 0.75, the five stuck surfaces, the default autopilot) with
# the turbulence below. The wind scenarios keep the default loop: the stiff yaw loop of
# smac-fdi-paper raises false alarms in turbulence (README "SMAC-FDI", "The yaw loop").
# The base of the other smac-fdi-wind-* and smac-fdi-fault-free-* files here.
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp. README "SMAC-FDI".
base: smac-fdi-paper-default-loop.yaml
name: smac-fdi-wind
# Sec. 4's wind: "a Dryden wind model ... gusts with velocities up to 25 % of the cruising
# speed" (7.5 m/s). Read as turbulence whose 3-sigma is 7.5 m/s on u and v: W20 = 18.1 m/s
# gives sigma_u = sigma_v = 2.5 m/s, sigma_w = 1.81 m/s at 100 m (docs/SCENARIO.md, wind).
wind:
  dryden: {wind_speed_20ft_mps: 18.1}
