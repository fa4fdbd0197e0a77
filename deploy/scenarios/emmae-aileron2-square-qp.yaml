# SPDX-License-Identifier: MIT
# emmae-aileron2-square (Rupp Fig. 37-38) with Q_p from a rule instead of the text's 0.0005
# (Eq. 4.60): Q_p = delta^2 t_s / T, the random walk's variance over the time T between two
# changes of the parameter equal to the squared change delta^2 (normalised by T_u = 0.1 rad),
# so that the EKF can follow one change within about T. Square wave: delta = 20 deg =
# 0.349 rad = 3.49, T = 2 s, t_s = 0.005 s: Q_p = 12.2 * 0.005 / 2 = 0.03.
name: emmae-aileron2-square-qp
aircraft: ../aircraft/rupp.yaml
surfaces:
  - {name: aileron2, clone_of: aileron, efficiency: 0.6}
  - {name: rudder2, clone_of: rudder, efficiency: 0.6}
duration_s: 15
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 38.4, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors:
    noise: true
    sigma: {gyro_radps: 0.02}   # Rupp Sec. 3.5: rate sensors, variance 0.0004 (rad/s)^2
    extra:
      - {name: p2, channel: p}
      - {name: r2, channel: r}
  recorder: {rate_divider: 4}
# Rupp Sec. 3.5 / 4.3 inputs: both ailerons a sin(w t), rudder 1 a sin(w t + pi). Open loop as
# in the thesis (no autopilot): the plant holds the trim commands plus these inputs, and so do
# the banks' u. emmae-aileron2-lock-autopilot runs the lock case with the autopilot on.
test_inputs:
  - {surface: aileron, amplitude_deg: 15.0, frequency_radps: 1.0}
  - {surface: aileron2, amplitude_deg: 15.0, frequency_radps: 1.0}
  - {surface: rudder, amplitude_deg: -15.0, frequency_radps: 1.0}
diagnosers:
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2], qp_actuators: 0.03}
faults:
  - {surface: aileron2, kind: oscillating, waveform: square, amplitude_deg: 10.0, period_s: 4.0, start_s: 5.0}
