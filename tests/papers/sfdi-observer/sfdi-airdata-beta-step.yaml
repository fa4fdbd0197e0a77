# SPDX-License-Identifier: MIT
# SFDI air-data fault (no row in Table 4): a 3 deg bias step on beta from 60 s.
base: sfdi-table4-base.yaml
name: sfdi-airdata-beta-step
faults:
  - {sensor: beta, kind: bias, value: 3.0, start_s: 60}
