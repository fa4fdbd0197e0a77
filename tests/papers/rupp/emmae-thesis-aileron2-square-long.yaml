# SPDX-License-Identifier: MIT
# emmae-thesis-aileron2-square with a 12 s period (edges every 6 s instead of 2 s), 20 s: not in
# the thesis. It shows why the 4 s wave is never isolated: after each edge aileron 1 is declared
# first and aileron 2 needs about 2.4 s to take over (diagnosis/mmae/README.md), longer than the
# 2 s between the 4 s wave's edges. Q_p 0.0005 as the text says.
base: emmae-thesis-aileron2-square.yaml
name: emmae-thesis-aileron2-square-long
duration_s: 20
faults:
  - {surface: aileron2, kind: oscillating, waveform: square, amplitude_deg: 10.0, period_s: 12.0, start_s: 5.0}
