# SPDX-License-Identifier: MIT
# SFDI, issue 21 (no latching): two sensor faults one after the other in one flight, a 5 deg/s
# q bias over 60-70 s and then a 5 m/s^2 az bias over 100-110 s (light turbulence, 30 m/s). The
# alarm must release within 5 s of each fault's end and the second be isolated as az.
base: ../../../deploy/scenarios/sfdi-robust.yaml
name: sfdi-two-faults
duration_s: 150
seed: 11
faults:
  - {sensor: q, kind: bias, value: 5.0, start_s: 60, end_s: 70}
  - {sensor: az, kind: bias, value: 5.0, start_s: 100, end_s: 110}
