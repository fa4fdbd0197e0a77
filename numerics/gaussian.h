// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Dense>

namespace fdisim::numerics {

/// ln of the zero-mean normal density of an m-vector r with covariance Q (the residual density
/// of a Kalman filter, Rupp Eq. 3.31),
///   f = (2 pi)^(-m/2) det(Q)^(-1/2) exp(-1/2 r^T Q^-1 r),
/// from the Cholesky factor of Q (kept in the log domain so that the Bayes update of Eq. 3.30
/// cannot underflow). Returns -infinity if the factorisation failed.
double gaussian_log_density(const Eigen::VectorXd& r, const Eigen::LLT<Eigen::MatrixXd>& Q_llt);

/// Same, factorising Q itself.
double gaussian_log_density(const Eigen::VectorXd& r, const Eigen::MatrixXd& Q);

}  // namespace fdisim::numerics
