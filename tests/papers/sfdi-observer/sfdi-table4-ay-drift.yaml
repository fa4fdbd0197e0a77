# SPDX-License-Identifier: MIT
# SFDI Table 4: a 2 m/s^3 drift on ay from 60 s. Paper's flight-data delay: 6.1 s.
base: sfdi-table4-base.yaml
name: sfdi-table4-ay-drift
faults:
  - {sensor: ay, kind: drift, rate: 2.0, start_s: 60}
