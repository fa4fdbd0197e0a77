# SPDX-License-Identifier: MIT
# EMMAE, Rupp Fig. 37-38: aileron 2 follows a square wave +-10 deg, period 4 s (ours: the figure
# is lost) from 5 s as the text says; Q_p 0.0005 as the text says. 15 s: the thesis isolates
# about 4.5 s after the failure.
base: ../../../deploy/scenarios/emmae-aileron2-lock.yaml
name: emmae-aileron2-square
duration_s: 15
diagnosers:
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {preset: paper, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2], qp_actuators: 0.0005}
faults:
  - {surface: aileron2, kind: oscillating, waveform: square, amplitude_deg: 10.0, period_s: 4.0, start_s: 5.0}
