// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <unsupported/Eigen/MatrixFunctions>

#include "diagnosis/smac_fdi/process_noise.h"

using fdisim::diagnosis::smac_fdi::discrete_process_noise;

namespace {

Eigen::Matrix3d sample_F() {
  Eigen::Matrix3d F;
  // A roll-dominated F like the SMAC-FDI aircraft's at 30 m/s, with cross terms.
  F << -12.0, 0.3, 1.1, -0.2, -5.0, 0.4, 0.6, -0.1, -3.0;
  return F;
}

// Composite Simpson on N intervals of phi(tau) Rw phi(tau)^T.
template <class Phi>
Eigen::Matrix3d integrate(Phi phi, const Eigen::Matrix3d& Rw, double Ts, int N) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  const double h = Ts / N;
  for (int i = 0; i <= N; ++i) {
    const double w = (i == 0 || i == N) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    const Eigen::Matrix3d P = phi(i * h);
    sum += w * P * Rw * P.transpose();
  }
  return sum * (h / 3.0);
}

}  // namespace

SCENARIO("R_w,k is the integral of Eq. (4) with phi(tau) = I + F tau") {
  const Eigen::Matrix3d F = sample_F();
  const Eigen::Vector3d w2(2.0, 1.5, 3.0);
  const double Ts = 0.02;
  const Eigen::Matrix3d R = discrete_process_noise(F, w2, Ts);
  const Eigen::Matrix3d num =
      integrate([&](double t) { return Eigen::Matrix3d(Eigen::Matrix3d::Identity() + F * t); },
                w2.asDiagonal(), Ts, 200);
  CHECK((R - num).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((R - R.transpose()).norm() == 0.0);

  THEN("it agrees with the paper's element formulas, R(3,2) corrected") {
    const double T = Ts, T2 = T * T, T3 = T2 * T;
    const double A1 = w2[0] * T2 / 2 * (1 + 2.0 / 3 * T * F(0, 0));
    const double A2 = w2[1] * T2 / 2 * (1 + 2.0 / 3 * T * F(1, 1));
    const double A3 = w2[2] * T2 / 2 * (1 + 2.0 / 3 * T * F(2, 2));
    const double R11 = w2[0] * T * (1 + F(0, 0) * T + F(0, 0) * F(0, 0) * T2 / 3) +
                       T3 / 3 * (w2[1] * F(0, 1) * F(0, 1) + w2[2] * F(0, 2) * F(0, 2));
    const double R21 = A1 * F(1, 0) + A2 * F(0, 1) + w2[2] * T3 / 3 * F(0, 2) * F(1, 2);
    const double R31 = A1 * F(2, 0) + A3 * F(0, 2) + w2[1] * T3 / 3 * F(0, 1) * F(2, 1);
    const double R32 = A2 * F(2, 1) + A3 * F(1, 2) + w2[0] * T3 / 3 * F(1, 0) * F(2, 0);
    CHECK(R(0, 0) == Approx(R11).epsilon(1e-12));
    CHECK(R(1, 0) == Approx(R21).epsilon(1e-12));
    CHECK(R(2, 0) == Approx(R31).epsilon(1e-12));
    CHECK(R(2, 1) == Approx(R32).epsilon(1e-12));
    // The text's A2 phi(2,1) in R(3,2) is not the integral (F(2,1) != F(3,2) here).
    const double R32_as_printed = A2 * F(1, 0) + A3 * F(1, 2) + w2[0] * T3 / 3 * F(1, 0) * F(2, 0);
    CHECK(std::abs(R(2, 1) - R32_as_printed) > 1e-6);
  }
  THEN("it is close to the exact discretisation with phi(tau) = exp(F tau)") {
    const Eigen::Matrix3d exact = integrate(
        [&](double t) { return Eigen::Matrix3d((F * t).exp()); }, w2.asDiagonal(), Ts, 200);
    // The first-order phi drops O(F^2 Ts^3) terms: about 1% at |F| Ts = 0.24.
    CHECK((R - exact).cwiseAbs().maxCoeff() < 0.02 * exact.cwiseAbs().maxCoeff());
  }
}
