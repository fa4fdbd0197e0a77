# SPDX-License-Identifier: MIT
# EMMAE beyond the thesis: emmae-aileron2-lock (Rupp Fig. 33-34) with the autopilot on. It holds
# the set point against the test inputs, so the net aileron command moves less and later away
# from the stuck position than in the open-loop thesis run, and isolation takes longer.
# The test inputs (Rupp Sec. 3.5 / 4.3) are added to the autopilot's commands (the autopilot
# holds the set point; the banks see the sum).
base: ../../../deploy/scenarios/emmae-aileron2-lock.yaml
name: emmae-aileron2-lock-autopilot
components:
  autopilot: {}
