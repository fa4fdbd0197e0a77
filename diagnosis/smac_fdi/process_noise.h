// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace fdisim::diagnosis::smac_fdi {

/// Discrete process-noise covariance of SMAC-FDI Eq. (4),
///   R_w,k = int_0^Ts phi(tau) R_w phi(tau)^T dtau  with  phi(tau) = I + F tau,
/// in closed form: R_w Ts + (F R_w + R_w F^T) Ts^2/2 + F R_w F^T Ts^3/3.
/// This equals the paper's element-wise formulas (Sec. 3.1.3, where the phi_(i,j) are the
/// entries of F) except R_w,k(3,2), whose first term the extraction gives as A2 phi_(2,1);
/// the integral gives A2 F(3,2). `Rw_diag` holds w1^2, w2^2, w3^2 [(rad/s^2)^2 s].
Eigen::Matrix3d discrete_process_noise(const Eigen::Matrix3d& F, const Eigen::Vector3d& Rw_diag,
                                       double Ts_s);

}  // namespace fdisim::diagnosis::smac_fdi
