# SPDX-License-Identifier: MIT
# Closes the loop loop-a -> loop-b -> loop-a.
name: loop-b
base: ./loop-a.yaml
