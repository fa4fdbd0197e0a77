# SPDX-License-Identifier: MIT
# SFDI Table 4: a 2 m/s^3 drift on ax from 60 s. Paper's flight-data delay: 6.2 s.
base: sfdi-table4-base.yaml
name: sfdi-table4-ax-drift
faults:
  - {sensor: ax, kind: drift, rate: 2.0, start_s: 60}
