# SPDX-License-Identifier: MIT
# emmae-thesis-aileron2-lock with the banks matched to the plant (ours, not the thesis): the
# simulator's 0.03 s actuator lag in the model (actuator_lag) and R_r from the sensors' noise
# (rr_from_sensors; the thesis's R_r = 1 is 25 times its own rate-sensor variance). Both raise
# the evidence that separates the clone ailerons (README "MMAE and EMMAE").
name: emmae-thesis-matched-aileron2-lock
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
    params: {model: thesis, actuator_lag: true, rr_from_sensors: true, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}
faults:
  - {surface: aileron2, kind: lock_in_place, start_s: 4.5}
