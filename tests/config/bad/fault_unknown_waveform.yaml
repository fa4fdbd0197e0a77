# SPDX-License-Identifier: MIT
# Waveforms are square or sine (line 13).
name: bad
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
faults:
  - surface: rudder
    kind: oscillating
    waveform: triangle
    amplitude_deg: 2
    period_s: 0.5
    start_s: 2
