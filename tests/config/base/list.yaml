# SPDX-License-Identifier: MIT
- not
- a map
