// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/observer_gain.h"

#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "numerics/discretize.h"

namespace fdisim::diagnosis::sfdi {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("design_observer_gain: " + what);
}

}  // namespace

ObserverGain design_observer_gain(const numerics::LinearModel& model, double dt_s,
                                  const GainDesign& design, ObserverVariant variant) {
  const auto n = model.A.rows(), m = model.B.cols(), p = model.C.rows();
  require(model.A.cols() == n && model.B.rows() == n && model.C.cols() == n &&
              model.D.rows() == p && model.D.cols() == m,
          "inconsistent A, B, C, D sizes");
  require(dt_s > 0.0, "dt_s must be > 0");
  require(design.process_std.size() == n, "process_std must have one entry per state");
  require(design.measurement_std.size() == p, "measurement_std must have one entry per output");
  require((design.process_std.array() >= 0.0).all(), "process_std must be >= 0");
  require((design.measurement_std.array() > 0.0).all(), "measurement_std must be > 0");
  const bool extra = design.process_density_extra.size() > 0;
  require(!extra || (design.process_density_extra.rows() == n &&
                     design.process_density_extra.cols() == n),
          "process_density_extra must be empty or n x n");
  const bool kfi = variant == ObserverVariant::kfi;
  if (kfi) {
    require(design.integrator_std.size() >= 1 && design.integrator_std.size() <= p,
            "integrator_std must have one entry per integrated output (1 .. outputs)");
    require((design.integrator_std.array() > 0.0).all(), "integrator_std must be > 0");
  }

  // Augmented continuous model: x_a = (dx, x_I), x_I' = w_I, y = C dx + D du + (x_I; 0).
  const auto pI = kfi ? design.integrator_std.size() : Eigen::Index{0};
  const auto na = n + pI;
  Eigen::MatrixXd Aa = Eigen::MatrixXd::Zero(na, na), Ba = Eigen::MatrixXd::Zero(na, m);
  Eigen::MatrixXd Ca = Eigen::MatrixXd::Zero(p, na), Qc = Eigen::MatrixXd::Zero(na, na);
  Aa.topLeftCorner(n, n) = model.A;
  Ba.topRows(n) = model.B;
  Ca.leftCols(n) = model.C;
  Qc.topLeftCorner(n, n) = design.process_std.array().square().matrix().asDiagonal();
  if (extra) Qc.topLeftCorner(n, n) += design.process_density_extra;
  if (kfi) {
    Ca.topRightCorner(pI, pI) = Eigen::MatrixXd::Identity(pI, pI);  // SFDI Eq. (9e): y_hat + y_I
    Qc.bottomRightCorner(pI, pI) = design.integrator_std.array().square().matrix().asDiagonal();
  }
  const numerics::DiscreteModel dm = numerics::zoh_discretize(Aa, Ba, Qc, dt_s);
  const Eigen::MatrixXd R = design.measurement_std.array().square().matrix().asDiagonal();

  ObserverGain g;
  g.variant = variant;
  g.Phi = dm.Phi;
  g.Gamma = dm.Gamma;
  g.C = Ca;
  g.D = model.D;
  // Filter Riccati equation = control DARE of the dual (Phi', C').
  g.dare = numerics::solve_dare(dm.Phi.transpose(), Ca.transpose(), dm.Qd, R);
  g.P_prior = g.dare.X;
  const Eigen::MatrixXd S = Ca * g.P_prior * Ca.transpose() + R;
  g.K = S.partialPivLu().solve(Ca * g.P_prior).transpose();  // P C' S^-1 (S symmetric)
  const Eigen::MatrixXd closed = (Eigen::MatrixXd::Identity(na, na) - g.K * Ca) * dm.Phi;
  g.closed_loop_radius = closed.eigenvalues().cwiseAbs().maxCoeff();
  return g;
}

}  // namespace fdisim::diagnosis::sfdi
