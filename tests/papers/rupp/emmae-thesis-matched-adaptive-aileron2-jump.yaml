# SPDX-License-Identifier: MIT
# emmae-thesis-matched-aileron2-jump with the jump rule (ours, not the thesis; README "MMAE and
# EMMAE", "The jump rule"): a lock-in-place position is piecewise constant, so each failure EKF
# gets a small base Q_p (1e-6: a hypothesis whose parameter must keep moving, as aileron 1's
# must to mimic a stuck aileron 2, is penalised fast), and when its own NIS summed over 5 steps
# passes the chi-square bound of tail 0.001 its Q_p is raised by 10 for that step (normalised
# by T_u = 0.1 rad: a standard deviation of 18 deg, the size of a 10-20 deg jump), so it
# absorbs a jump at once. Every failure EKF gets the same rule. The matched banks
# (actuator_lag, rr_from_sensors) make the NIS test calibrated: R_r is the sensors' noise.
base: emmae-thesis-matched-aileron2-jump.yaml
name: emmae-thesis-matched-adaptive-aileron2-jump
diagnosers:
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {preset: paper, model: thesis, actuator_lag: true, rr_from_sensors: true, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2], qp_actuators: 1.0e-6, qp_sensors: 1.0e-6, jump_window_steps: 5, jump_tail: 0.001, jump_qp: 10}
