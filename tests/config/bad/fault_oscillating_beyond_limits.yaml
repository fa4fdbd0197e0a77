# SPDX-License-Identifier: MIT
# offset 10 + amplitude 20 deg leaves the rudder's +-25 deg (line 14).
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
    waveform: sine
    amplitude_deg: 20
    offset_deg: 10
    period_s: 0.5
    start_s: 2
