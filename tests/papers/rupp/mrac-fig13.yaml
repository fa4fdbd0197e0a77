# SPDX-License-Identifier: MIT
# Rupp Fig. 13: mrac-fig11.yaml with Gamma = 0.15 I (Eq. 2.72).
base: mrac-fig11.yaml
name: mrac-fig13
components:
  mrac: {Gamma: 0.15}
