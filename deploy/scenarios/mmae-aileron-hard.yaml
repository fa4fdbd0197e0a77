# SPDX-License-Identifier: MIT
# MMAE, Rupp Fig. 23-24: aileron 1 fails hard (floats: no effect at all, Sec. 3.4) at 4.5 s,
# inputs 0.0873 sin t, on Rupp's aircraft with redundant ailerons, rudders and rate gyros: the
# bank of hard-failure hypotheses isolates it within 0.3 s. The thesis's other MMAE runs are
# short files on this one in tests/papers/rupp/ (README "MMAE and EMMAE").
name: mmae-aileron-hard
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
# Rupp Sec. 3.5 / 4.3 inputs: both ailerons a sin(w t), rudder 1 a sin(w t + pi). Open loop as
# in the thesis (no autopilot): the plant holds the trim commands plus these inputs, and so do
# the banks' u. tests/papers/rupp/emmae-aileron2-lock-autopilot.yaml runs a lock with the
# autopilot on.
test_inputs:
  - {surface: aileron, amplitude_deg: 5.0, frequency_radps: 1.0}
  - {surface: aileron2, amplitude_deg: 5.0, frequency_radps: 1.0}
  - {surface: rudder, amplitude_deg: -5.0, frequency_radps: 1.0}
diagnosers:
  - name: mmae
    kind: mmae
    rate_hz: 200
    params: {preset: paper, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}
faults:
  - {surface: aileron, kind: floating, start_s: 4.5}
