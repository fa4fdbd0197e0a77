# SPDX-License-Identifier: MIT
# A typo in a fault key (line 15).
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
    amplitude_deg: 2
    ofset_deg: 1
    period_s: 0.5
    start_s: 2
