// SPDX-License-Identifier: MIT
#include "diagnosis/smac_fdi/process_noise.h"

namespace fdisim::diagnosis::smac_fdi {

Eigen::Matrix3d discrete_process_noise(const Eigen::Matrix3d& F, const Eigen::Vector3d& Rw_diag,
                                       double Ts_s) {
  // SMAC-FDI Eq. (4), integrated term by term (the integrand is quadratic in tau).
  const Eigen::Matrix3d Rw = Rw_diag.asDiagonal();
  const Eigen::Matrix3d FRw = F * Rw;
  const double T2 = Ts_s * Ts_s;
  Eigen::Matrix3d R =
      Rw * Ts_s + (FRw + FRw.transpose()) * (0.5 * T2) + (FRw * F.transpose()) * (T2 * Ts_s / 3.0);
  return 0.5 * (R + R.transpose());  // exactly symmetric
}

}  // namespace fdisim::diagnosis::smac_fdi
