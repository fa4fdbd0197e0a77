# SPDX-License-Identifier: MIT
# The small UAV of Ducard, "SMAC-FDI" (AMCS 2015), Table A1 and Eq. (2).
# Units: SI, angles in radians, coefficients non-dimensional per radian unless said.
#
# Values the paper does not give (chosen, with the reasoning):
# - mass_kg: 25. Not in the paper. Its inertia (Ixx 2.56, Iyy 10.9, Izz 11.3 kg m^2) and 3.1 m
#   span are those of a 20-30 kg research aircraft (Rupp's 28 kg ETH model has 2.24/6.37/6.37);
#   25 kg gives a trim angle of attack of about 4.6 deg at 30 m/s, well inside the linear range
#   of C_Z = C_Z1 + C_Zalpha alpha.
# - air_density_kgpm3: 1.225, ISA sea level, held constant (low-altitude flight; the
#   diagnosers are given the same value).
# - thrust: a throttle-proportional thrust along body x, max 100 N with a 0.2 s lag (electric
#   motor). Trim needs about 40 N at 30 m/s.
# - actuators: +-25 deg, 3.5 rad/s (200 deg/s), 0.03 s lag: a typical digital servo.
name: smac-fdi
mass_kg: 25.0
inertia_kgm2:            # I^b, Table A1 (Ixz = Izx = 0.5)
  - [2.56, 0.0, 0.5]
  - [0.0, 10.9, 0.0]
  - [0.5, 0.0, 11.3]
wing_area_m2: 1.80       # S
span_m: 3.1              # b
chord_m: 0.58            # c-bar
air_density_kgpm3: 1.225
gravity_mps2: 9.81
force_axes: body         # C_X, C_Y, C_Z along body axes (Table A1)
coefficients:
  CX: {constant: -2.12e-2, alpha: -2.66e-2}     # C_X1, C_Xalpha
  CY: {beta: -3.79e-1}                          # C_Y1 (Eq. 3: side force proportional to beta)
  CZ: {constant: 1.29e-2, alpha: -3.25}         # C_Z1, C_Zalpha
  Cl: {beta: -1.30e-2, p_hat: -1.92e-1, r_hat: 3.61e-2}   # C_Lbeta, C_Lp~, C_Lr~
  Cm: {constant: 2.08e-2, alpha: -9.03e-2, q_hat: -9.83}  # C_M1, C_Malpha, C_Mq~
  Cn: {beta: 8.67e-2, r_hat: -2.14e-1}                    # C_Nbeta, C_Nr~
thrust:
  max_thrust_N: 100.0
  time_constant_s: 0.2
actuator_defaults:      # every surface takes these unless it sets its own
  min_deg: -25.0
  max_deg: 25.0
  rate_limit_degps: 200.0
  time_constant_s: 0.03
surfaces:                # delta = [da1 da2 de1 de2 dr] (Section 2.1), each independent
  - name: aileron1       # left aileron
    group: aileron
    dCl: -3.395e-2       # C_La1 = -C_La2
    dCm: 0.389e-1        # C_Ma1 = C_Ma2
  - name: aileron2       # right aileron
    group: aileron
    dCl: 3.395e-2
    dCm: 0.389e-1
  - name: elevator1      # left elevator
    group: elevator
    dCl: -0.485e-2       # C_Le1 = -C_Le2
    dCm: 2.725e-1        # C_Me1 = C_Me2 = C_Me / 2
  - name: elevator2      # right elevator
    group: elevator
    dCl: 0.485e-2
    dCm: 2.725e-1
  - name: rudder
    group: rudder
    dCn: 5.34e-2         # C_Ndr
