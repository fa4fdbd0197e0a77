# SPDX-License-Identifier: MIT
# The default scenario with the autopilot at the base rate, 200 Hz (the default until
# 2026-12-14): the multi-process benchmark measures it next to
# the default (3 hops per base step on the feedback loop instead of 0.75).
name: straight-and-level-autopilot-200hz
aircraft: ../../deploy/aircraft/smac-fdi.yaml
duration_s: 300
base_rate_hz: 200                     # base step 5 ms
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {substeps: 1}
  sensors: {noise: true}
  autopilot: {reference: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}}
  recorder: {rate_divider: 4}         # 50 Hz records
faults: []
