# SPDX-License-Identifier: MIT
# The flight of the SFDI Table 4 rows in simulation and of the air-data rows beside them:
# deploy/scenarios/sfdi-fault-free.yaml (the deployed observer: KFI, the tuned weights, 5 %
# derivative error in its model; light Dryden turbulence, SMAC-FDI Table 1 sensor noise)
# shortened to 90 s at seed 7. Each row adds its fault from 60 s (the observer is armed after
# 10 s). The observer is not written again here: the resolved scenario keeps its weights path
# as deploy/scenarios/ wrote it (../sfdi/weights.txt), so a row's run id and fingerprint do not
# depend on the folder the row lives in.
base: ../../../deploy/scenarios/sfdi-fault-free.yaml
name: sfdi-table4-base
duration_s: 90
seed: 7
