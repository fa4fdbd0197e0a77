# SPDX-License-Identifier: MIT
# SFDI Table 4: a 5 m/s^2 bias step on az from 60 s. Paper's flight-data delay: 3.6 s.
base: sfdi-table4-base.yaml
name: sfdi-table4-az-step
faults:
  - {sensor: az, kind: bias, value: 5.0, start_s: 60}
