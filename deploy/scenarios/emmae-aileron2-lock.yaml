# SPDX-License-Identifier: MIT
# EMMAE, Rupp Fig. 33-34: aileron 2 locks in place at 4.5 s, inputs 0.2618 sin t. The extended
# bank isolates it in about 1.3 s and estimates where it stuck, which MMAE's hard-failure
# hypotheses cannot (tests/papers/rupp/mmae-aileron2-lock.yaml). The thesis's other EMMAE runs
# are short files on this one in tests/papers/rupp/ (README "MMAE and EMMAE").
name: emmae-aileron2-lock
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
# the banks' u. tests/papers/rupp/emmae-aileron2-lock-autopilot.yaml runs it with the autopilot on.
test_inputs:
  - {surface: aileron, amplitude_deg: 15.0, frequency_radps: 1.0}
  - {surface: aileron2, amplitude_deg: 15.0, frequency_radps: 1.0}
  - {surface: rudder, amplitude_deg: -15.0, frequency_radps: 1.0}
diagnosers:
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {preset: paper, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}
faults:
  - {surface: aileron2, kind: lock_in_place, start_s: 4.5}
