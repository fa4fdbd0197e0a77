# SPDX-License-Identifier: MIT
# Rupp Fig. 15: mrac-fig11.yaml with Lambda = s+10 and Gamma = 0.2 I (Eq. 2.73-2.75).
base: mrac-fig11.yaml
name: mrac-fig15
components:
  mrac: {Lambda_roots: [-10], Gamma: 0.2}
