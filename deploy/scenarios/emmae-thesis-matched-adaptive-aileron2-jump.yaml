# SPDX-License-Identifier: MIT
# emmae-thesis-matched-aileron2-jump with the jump rule (ours, not the thesis; README "MMAE and
# EMMAE", "The jump rule"): a lock-in-place position is piecewise constant, so each failure EKF
# gets a small base Q_p (1e-6: a hypothesis whose parameter must keep moving, as aileron 1's
# must to mimic a stuck aileron 2, is penalised fast), and when its own NIS summed over 5 steps
# passes the chi-square bound of tail 0.001 its Q_p is raised by 10 for that step (normalised
# by T_u = 0.1 rad: a standard deviation of 18 deg, the size of a 10-20 deg jump), so it
# absorbs a jump at once. Every failure EKF gets the same rule. The matched banks
# (actuator_lag, rr_from_sensors) make the NIS test calibrated: R_r is the sensors' noise.
name: emmae-thesis-matched-adaptive-aileron2-jump
aircraft: ../aircraft/rupp.yaml
surfaces:
  - {name: aileron2, clone_of: aileron, efficiency: 0.6}
  - {name: rudder2, clone_of: rudder, efficiency: 0.6}
duration_s: 10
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
test_inputs:
  - {surface: aileron, amplitude_deg: 15.0, frequency_radps: 1.0}
  - {surface: aileron2, amplitude_deg: 15.0, frequency_radps: 1.0}
  - {surface: rudder, amplitude_deg: -15.0, frequency_radps: 1.0}
diagnosers:
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {model: thesis, actuator_lag: true, rr_from_sensors: true, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2], qp_actuators: 1.0e-6, qp_sensors: 1.0e-6, jump_window_steps: 5, jump_tail: 0.001, jump_qp: 10}
faults:
  - {surface: aileron2, kind: stuck, angle_deg: 10.0, start_s: 4.5}
