# SPDX-License-Identifier: MIT
# SFDI Table 4: a 5 deg/s^2 drift on r from 60 s. Paper's flight-data delay: 1.7 s.
base: sfdi-table4-base.yaml
name: sfdi-table4-r-drift
faults:
  - {sensor: r, kind: drift, rate: 5.0, start_s: 60}
