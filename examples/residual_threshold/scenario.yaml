# SPDX-License-Identifier: MIT
# The example plugin diagnoser on a roll-rate gyro bias. Run from the repository root:
#   FDISIM_PLUGIN_PATH=build/examples/residual_threshold \
#     build/bin/fdisim run examples/residual_threshold/scenario.yaml --plots
name: example-residual-threshold
plugins: [fdisim_example_residual_threshold]   # lib<name>.so, found through FDISIM_PLUGIN_PATH
aircraft: ../../deploy/aircraft/smac-fdi.yaml
duration_s: 60
base_rate_hz: 200
seed: 5
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  - {sensor: p, kind: bias, value: 5, start_s: 20, end_s: 40}   # deg/s
diagnosers:
  - {name: rates, kind: residual_threshold, rate_hz: 50, params: {threshold_deg_s: 2.0}}
