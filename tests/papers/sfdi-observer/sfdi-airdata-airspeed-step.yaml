# SPDX-License-Identifier: MIT
# SFDI air-data fault (no row in Table 4): a 10 m/s bias step on airspeed from 60 s.
base: sfdi-table4-base.yaml
name: sfdi-airdata-airspeed-step
faults:
  - {sensor: airspeed, kind: bias, value: 10.0, start_s: 60}
