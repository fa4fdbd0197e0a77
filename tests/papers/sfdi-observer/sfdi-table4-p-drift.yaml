# SPDX-License-Identifier: MIT
# SFDI Table 4: a 5 deg/s^2 drift on p from 60 s. Paper's flight-data delay: 2.8 s.
base: sfdi-table4-base.yaml
name: sfdi-table4-p-drift
faults:
  - {sensor: p, kind: drift, rate: 5.0, start_s: 60}
