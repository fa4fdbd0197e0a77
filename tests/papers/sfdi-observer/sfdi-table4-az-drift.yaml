# SPDX-License-Identifier: MIT
# SFDI Table 4: a 2 m/s^3 drift on az from 60 s. Paper's flight-data delay: 4.5 s.
base: sfdi-table4-base.yaml
name: sfdi-table4-az-drift
faults:
  - {sensor: az, kind: drift, rate: 2.0, start_s: 60}
