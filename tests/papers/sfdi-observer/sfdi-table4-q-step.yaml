# SPDX-License-Identifier: MIT
# SFDI Table 4: a 5 deg/s bias step on q from 60 s. Paper's flight-data delay: 1.1 s.
base: sfdi-table4-base.yaml
name: sfdi-table4-q-step
faults:
  - {sensor: q, kind: bias, value: 5.0, start_s: 60}
