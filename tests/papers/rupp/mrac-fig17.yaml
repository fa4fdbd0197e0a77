# SPDX-License-Identifier: MIT
# Rupp Fig. 17: mrac-fig15.yaml (Eq. 2.73-2.75) with the reference 0.0873 sin(0.1 t) rad about
# the trim pitch.
base: mrac-fig15.yaml
name: mrac-fig17
components:
  mrac: {reference: sine}
