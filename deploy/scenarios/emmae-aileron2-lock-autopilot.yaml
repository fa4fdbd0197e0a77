# SPDX-License-Identifier: MIT
# EMMAE beyond the thesis: emmae-aileron2-lock (Rupp Fig. 33-34) with the autopilot on. It holds
# the set point against the test inputs, so the net aileron command moves less and later away
# from the stuck position than in the open-loop thesis run, and isolation takes longer.
name: emmae-aileron2-lock-autopilot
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
  autopilot: {}
  recorder: {rate_divider: 4}
# Rupp Sec. 3.5 / 4.3 inputs: both ailerons a sin(w t), rudder 1 a sin(w t + pi), added to the
# autopilot's commands (the autopilot holds the set point; the banks see the sum).
test_inputs:
  - {surface: aileron, amplitude_deg: 15.0, frequency_radps: 1.0}
  - {surface: aileron2, amplitude_deg: 15.0, frequency_radps: 1.0}
  - {surface: rudder, amplitude_deg: -15.0, frequency_radps: 1.0}
diagnosers:
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}
faults:
  - {surface: aileron2, kind: lock_in_place, start_s: 4.5}
