# SPDX-License-Identifier: MIT
# EMMAE, Rupp Fig. 35-36: aileron 2 jumps to 10 deg (0.1745 rad, our choice: the figure is lost) at 4.5 s and stays.
# deploy/scenarios/emmae-aileron2-lock.yaml with this fault.
base: ../../../deploy/scenarios/emmae-aileron2-lock.yaml
name: emmae-aileron2-jump
faults:
  - {surface: aileron2, kind: stuck, angle_deg: 10.0, start_s: 4.5}
