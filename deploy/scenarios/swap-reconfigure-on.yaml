# SPDX-License-Identifier: MIT
# Closing the loop (README "Swapping diagnosers"): swap-reconfigure-off.yaml (elevator1 sticks at
# 4 deg at 10 s and stays; SMAC-FDI, active, isolates it) with components.autopilot.reconfigure
# on: the autopilot then leaves elevator1 out of the pitch allocation and drives elevator2 alone.
# A file on a base: every key of swap-reconfigure-off.yaml but those set here.
base: swap-reconfigure-off.yaml
name: swap-reconfigure-on
components:
  autopilot: {reconfigure: true}
