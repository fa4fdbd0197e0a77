# SPDX-License-Identifier: MIT
# SFDI Table 4: a 5 deg/s bias step on p from 60 s. Paper's flight-data delay: 4.5 s.
base: sfdi-table4-base.yaml
name: sfdi-table4-p-step
faults:
  - {sensor: p, kind: bias, value: 5.0, start_s: 60}
