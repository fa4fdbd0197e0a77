# SPDX-License-Identifier: MIT
# Rupp sec. 3.5 / 4.3, the MMAE and EMMAE test set-up: rupp-straight-and-level.yaml with two
# ailerons (efficiencies 1.0 and 0.6), two rudders (1.0 and 0.6), two roll-rate and two
# yaw-rate gyros, at the set point u = 38.40 m/s. Faults only on the redundant components,
# one at a time:
#  - 10 s: aileron2 locks in place (Rupp Eq. 2.2);
#  - 25 s: the second roll-rate gyro emits h_f(t) = 0.5 + 0.5 sin(2t) rad/s in place of the
#    rate (Rupp sec. 4.3, Fig. 39; Eq. 4.4 with y_bar = h_f), 0.5 rad/s = 28.6479 deg/s;
#  - 40 s: rudder2 floats (a hard actuator failure of Rupp sec. 3.4: no effect at all);
#  - 55 s: the second yaw-rate gyro fails hard (white noise only, Rupp sec. 3.4).
base: rupp-straight-and-level.yaml
name: rupp-mmae-redundant
surfaces:
  - {name: aileron2, clone_of: aileron, efficiency: 0.6}
  - {name: rudder2, clone_of: rudder, efficiency: 0.6}
duration_s: 70
components:
  sensors:
    extra:
      - {name: p2, channel: p}
      - {name: r2, channel: r}
faults:
  - {surface: aileron2, kind: lock_in_place, start_s: 10, end_s: 25}
  - {sensor: p2, kind: signal, mode: replace, offset: 28.64788975654116,
     amplitude: 28.64788975654116, frequency_radps: 2.0, start_s: 25, end_s: 40}
  - {surface: rudder2, kind: floating, start_s: 40, end_s: 55}
  - {sensor: r2, kind: hard_failure, sigma: 4.58, start_s: 55}
