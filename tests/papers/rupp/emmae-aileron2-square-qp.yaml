# SPDX-License-Identifier: MIT
# emmae-aileron2-square (Rupp Fig. 37-38) with Q_p from a rule instead of the text's 0.0005
# (Eq. 4.60): Q_p = delta^2 t_s / T, the random walk's variance over the time T between two
# changes of the parameter equal to the squared change delta^2 (normalised by T_u = 0.1 rad),
# so that the EKF can follow one change within about T. Square wave: delta = 20 deg =
# 0.349 rad = 3.49, T = 2 s, t_s = 0.005 s: Q_p = 12.2 * 0.005 / 2 = 0.03.
base: emmae-aileron2-square.yaml
name: emmae-aileron2-square-qp
diagnosers:
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {preset: paper, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2], qp_actuators: 0.03}
