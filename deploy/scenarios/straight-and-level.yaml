# SPDX-License-Identifier: MIT
# The default scenario: the SMAC-FDI aircraft flies a 300 s straight-and-level leg at 30 m/s
# (SMAC-FDI Section 4 flight condition), sensor noise of Table 1 on, no fault.
name: straight-and-level
aircraft: ../aircraft/smac-fdi.yaml   # relative to this file
duration_s: 300
base_rate_hz: 200                     # base step 5 ms
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {substeps: 1}
  sensors: {noise: true}
  autopilot: {rate_divider: 4, reference: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}}  # 50 Hz
  recorder: {rate_divider: 4}         # 50 Hz records
faults: []
