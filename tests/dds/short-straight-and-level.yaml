# SPDX-License-Identifier: MIT
# The default scenario (deploy/scenarios/straight-and-level.yaml) shortened to 20 s, so the
# multi-process tests stay fast.
name: short-straight-and-level
aircraft: ../../deploy/aircraft/smac-fdi.yaml
duration_s: 20
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {substeps: 1}
  sensors: {noise: true}
  autopilot: {reference: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}}
  recorder: {rate_divider: 4}
faults: []
