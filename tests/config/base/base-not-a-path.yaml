# SPDX-License-Identifier: MIT
base: [flight.yaml]
