# SPDX-License-Identifier: MIT
# The SFDI paper's discrete gust (sec. 4): amplitude v_Bwind = (3.5, 3.5, 3.0) m/s over
# (120, 120, 80) m in body axes, the MIL-F-8785C 1-cosine ramp that then holds. At 30 m/s
# u and v peak 4 s and w 2.67 s after the start. The paper's continuous moderate Von
# Karman turbulence is not implemented; Dryden moderate is the nearest (add
# `dryden: {intensity: moderate}`). A p-gyro drift of 2 deg/s per second from 40 s
# (SFDI Fig. 3) gives the observer something to find in the gust.
name: wind-gust-sfdi
aircraft: ../../deploy/aircraft/smac-fdi.yaml
duration_s: 60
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
  - {sensor: p, kind: drift, rate: 2.0, start_s: 40}
wind:
  gusts:
    - {amplitude_mps: [3.5, 3.5, 3.0], length_m: [120, 120, 80], start_s: 10,
       frame: body, shape: ramp_hold}
