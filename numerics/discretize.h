// SPDX-License-Identifier: MIT
// From continuous to discrete time: the matrix exponential, zero-order hold, Van Loan's process
// noise, and the Euler forward step for the schemes that use it on purpose.
#pragma once

#include <Eigen/Core>

#include "numerics/discrete_model.h"
#include "numerics/linear_model.h"

namespace fdisim::numerics {

/// e^M by Eigen's MatrixFunctions module: scaling and squaring of a Pade approximant whose
/// degree (3 to 13) is chosen from the 1-norm (Higham, SIAM J. Matrix Anal. Appl. 26(4), 2005).
/// The one exponential of the project: every discretisation here calls it.
Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& M);

/// Zero-order hold of dx/dt = A x + B u over dt: Phi = e^{A dt}, Gamma = int_0^dt e^{A s} ds B,
/// both read off one exponential, [Phi Gamma; 0 I] = e^{[A B; 0 0] dt}. Exact when u is held
/// constant over each step. C, D and Qd are left empty. Throws std::invalid_argument on sizes
/// that do not fit or dt_s <= 0.
DiscreteModel zoh_discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt_s);

/// The same, with the process noise of spectral density Qc (n x n) added to dx/dt:
/// Qd = van_loan_process_noise(A, Qc, dt_s).
DiscreteModel zoh_discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Qc, double dt_s);

/// Qd = int_0^dt e^{A s} Qc e^{A' s} ds by Van Loan's method (IEEE TAC 23(3), 1978):
/// e^{[-A Qc; 0 A'] dt} = [. Phi^-1 Qd; 0 Phi'], so Qd = (Phi')' (Phi^-1 Qd), symmetrised.
Eigen::MatrixXd van_loan_process_noise(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Qc,
                                       double dt_s);

/// Euler forward discretisation (Rupp Eq. 3.36-3.37): Phi = ts A + I, Gamma = ts B, C and D
/// as they are (validated(model) first, so an empty D becomes zero). Not exact: a scheme that
/// uses it does so because its paper does. Throws std::invalid_argument unless ts_s > 0.
DiscreteModel euler_discretize(const LinearModel& model, double ts_s);

}  // namespace fdisim::numerics
