# SPDX-License-Identifier: MIT
name: on-list
base: list.yaml
