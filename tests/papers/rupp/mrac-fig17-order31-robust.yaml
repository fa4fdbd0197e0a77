# SPDX-License-Identifier: MIT
# mrac-fig17-order31.yaml with the default (robust) preset: the projection keeps theta1, and
# with it the controller's own pole, where the aircraft puts it (docs/schemes/mrac.md).
base: mrac-fig17-order31.yaml
name: mrac-fig17-order31-robust
components:
  mrac: {preset: robust}
