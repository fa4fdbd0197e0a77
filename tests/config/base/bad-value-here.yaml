# SPDX-License-Identifier: MIT
base: flight.yaml
name: bad-value-here
faults:
  - {surface: elevator1, kind: stuck, angle_deg: 2.0, start_s: 100}
