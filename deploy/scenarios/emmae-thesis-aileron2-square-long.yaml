# SPDX-License-Identifier: MIT
# emmae-thesis-aileron2-square with a 12 s period (edges every 6 s instead of 2 s), 20 s: not in
# the thesis. It shows why the 4 s wave is never isolated: after each edge aileron 1 is declared
# first and aileron 2 needs about 2.4 s to take over (diagnosis/mmae/README.md), longer than the
# 2 s between the 4 s wave's edges. Q_p 0.0005 as the text says.
name: emmae-thesis-aileron2-square-long
aircraft: ../aircraft/rupp.yaml
surfaces:
  - {name: aileron2, clone_of: aileron, efficiency: 0.6}
  - {name: rudder2, clone_of: rudder, efficiency: 0.6}
duration_s: 20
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
    params: {model: thesis, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2], qp_actuators: 0.0005}
faults:
  - {surface: aileron2, kind: oscillating, waveform: square, amplitude_deg: 10.0, period_s: 12.0, start_s: 5.0}
