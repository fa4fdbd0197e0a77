// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace fdisim::diagnosis {

/// R_r of a bank's filters: rr I_p (Rupp Eq. 3.38 / 4.61), or diag(rr_diag) when given.
Eigen::MatrixXd measurement_noise(double rr, const Eigen::VectorXd& rr_diag, int outputs);

}  // namespace fdisim::diagnosis
