# SPDX-License-Identifier: MIT
# The default flight in a steady 5 m/s wind from the west (blowing east) with moderate
# Dryden turbulence (MIL-F-8785C low altitude, W20 = 30 kt = 15.4 m/s; at 100 m AGL
# sigma_w = 1.54 m/s, sigma_u = sigma_v = 2.13 m/s). docs/WIND.md.
# SMAC-FDI sec. 4 ("velocities up to 25 % of the cruising speed", 7.5 m/s at 30 m/s) reads
# as a 3-sigma of 7.5 m/s on u, i.e. sigma_u = 2.5 m/s: `intensity` is a level, for that
# write `wind_speed_20ft_mps: 18.1`, or `sigma_mps: [2.5, 2.5, 1.81]` with
# `scale_length_m: [...]` for explicit values.
name: wind-dryden
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 300
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  recorder: {rate_divider: 4}
faults: []
wind:
  constant_N_mps: [0.0, 5.0, 0.0]   # north, east, down [m/s]: air moving east
  dryden: {intensity: moderate}      # or {wind_speed_20ft_mps: 15.4}
  # The SMAC-FDI discrete reading of "up to 25 % of cruise speed": a 7.5 m/s crosswind
  # bump over 60 m (back to calm after 120 m) at 150 s.
  gusts:
    - {amplitude_mps: [0.0, 7.5, 0.0], length_m: [60, 60, 60], start_s: 150,
       frame: ned, shape: full_cosine}
