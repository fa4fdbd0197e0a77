# SPDX-License-Identifier: MIT
# A roll-rate gyro bias, diagnosed by a process of your own (kind external, docs/PROTOCOL.md).
# fdisim launch starts every member but `ext` and waits for it; start the example process with
# the same domain (docs/EXTENDING.md, path 2):
#   build/bin/fdisim launch examples/external_diagnoser/scenario.yaml --domain 42 &
#   build/examples/external_diagnoser/fdisim_example_external_diagnoser --domain 42 \
#     --last-step 4000 --rate-divider 4 --profile deploy/dds/localhost.xml
name: example-external-diagnoser
aircraft: ../../deploy/aircraft/smac-fdi.yaml
duration_s: 20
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
  - {sensor: p, kind: bias, value: 5, start_s: 8, end_s: 14}   # deg/s
diagnosers:
  - name: ext
    kind: external
    rate_hz: 50
    params:
      targets: [p, q, r]
      signals: [p_lowpass_radps, q_lowpass_radps, r_lowpass_radps, threshold_radps]
      inputs: [sensor_readings]
