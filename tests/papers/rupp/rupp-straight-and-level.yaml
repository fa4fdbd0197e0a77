# SPDX-License-Identifier: MIT
# The Rupp aircraft (deploy/aircraft/rupp.yaml) trimmed at Rupp's MMAE set point (sec. 3.5:
# u = 38.40 m/s, w = 1.083 m/s, i.e. V = 38.4 m/s) and flown straight and level for 120 s.
# The base of rupp-mmae-redundant.yaml and rupp-mrac-elevators.yaml (and of the mrac-* files).
name: rupp-straight-and-level
aircraft: ../../../deploy/aircraft/rupp.yaml
duration_s: 120
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 38.4, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  recorder: {rate_divider: 4}
faults: []
