# SPDX-License-Identifier: MIT
# SFDI Table 4: a 5 deg/s bias step on r from 60 s. Paper's flight-data delay: 1.3 s.
base: sfdi-table4-base.yaml
name: sfdi-table4-r-step
faults:
  - {sensor: r, kind: bias, value: 5.0, start_s: 60}
