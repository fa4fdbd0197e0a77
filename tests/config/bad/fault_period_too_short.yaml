# SPDX-License-Identifier: MIT
# A period shorter than two base steps aliases (line 15).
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
    waveform: square
    amplitude_deg: 2
    period_s: 0.005
    start_s: 2
