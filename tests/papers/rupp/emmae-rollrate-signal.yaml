# SPDX-License-Identifier: MIT
# EMMAE, Rupp Fig. 39-40: roll-rate sensor 1 emits 0.5 + 0.5 sin(2t) rad/s (28.6479 deg/s) in place of the rate from 4.5 s;
# Q_p 0.01 for the sensor hypotheses as the text says.
base: ../../../deploy/scenarios/emmae-aileron2-lock.yaml
name: emmae-rollrate-signal
diagnosers:
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {preset: paper, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2], qp_sensors: 0.01}
faults:
  - {sensor: p, kind: signal, mode: replace, offset: 28.64788975654116, amplitude: 28.64788975654116, frequency_radps: 2.0, start_s: 4.5}
