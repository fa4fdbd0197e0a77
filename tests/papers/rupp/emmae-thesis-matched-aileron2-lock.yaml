# SPDX-License-Identifier: MIT
# emmae-thesis-aileron2-lock with the banks matched to the plant (ours, not the thesis): the
# simulator's 0.03 s actuator lag in the model (actuator_lag) and R_r from the sensors' noise
# (rr_from_sensors; the thesis's R_r = 1 is 25 times its own rate-sensor variance). Both raise
# the evidence that separates the clone ailerons (README "MMAE and EMMAE").
base: emmae-thesis-aileron2-lock.yaml
name: emmae-thesis-matched-aileron2-lock
diagnosers:
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {preset: paper, model: thesis, actuator_lag: true, rr_from_sensors: true, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}
