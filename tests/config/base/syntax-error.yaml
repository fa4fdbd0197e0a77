# SPDX-License-Identifier: MIT
name: [unclosed
