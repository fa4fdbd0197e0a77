// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/measurement_noise.h"

namespace fdisim::diagnosis {

Eigen::MatrixXd measurement_noise(double rr, const Eigen::VectorXd& rr_diag, int outputs) {
  if (rr_diag.size() == 0) return rr * Eigen::MatrixXd::Identity(outputs, outputs);
  return rr_diag.asDiagonal();
}

}  // namespace fdisim::diagnosis
