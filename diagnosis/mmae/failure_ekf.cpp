// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/failure_ekf.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "numerics/chi_square.h"
#include "numerics/gaussian.h"

namespace fdisim::diagnosis {
namespace {

void require(bool ok, const char* where, const char* field, const std::string& expected) {
  if (ok) return;
  std::ostringstream msg;
  msg << where << ": " << field << ": expected " << expected;
  throw std::invalid_argument(msg.str());
}

}  // namespace

FailureParameterModel::FailureParameterModel(numerics::DiscreteModel d, FailureParameterKind kind,
                                             int index)
    : kind_(kind), index_(index) {
  const Eigen::Index n = d.Phi.rows();
  const Eigen::Index m = d.Gamma.cols();
  const Eigen::Index p = d.C.rows();
  require(n > 0 && d.Phi.cols() == n && d.Gamma.rows() == n && d.C.cols() == n,
          "FailureParameterModel", "model", "consistent Phi, Gamma, C");
  if (d.D.size() == 0) d.D = Eigen::MatrixXd::Zero(p, m);
  const Eigen::Index limit = kind == FailureParameterKind::actuator_position ? m : p;
  require(index >= 0 && index < limit, "FailureParameterModel", "index",
          "an index below " + std::to_string(limit));
  F_z_ = Eigen::MatrixXd::Zero(n + 1, n + 1);
  F_z_.topLeftCorner(n, n) = d.Phi;
  F_z_(n, n) = 1.0;  // theta(t+1) = theta(t)
  G_z_ = Eigen::MatrixXd::Zero(n + 1, m);
  H_z_ = Eigen::MatrixXd::Zero(p, n + 1);
  D_z_ = d.D;
  if (kind == FailureParameterKind::actuator_position) {
    F_z_.block(0, n, n, 1) = d.Gamma.col(index);  // Rupp Eq. 4.44: M = G_u^(i)
    G_z_.topRows(n) = d.Gamma;
    G_z_.col(index).setZero();     // Rupp Eq. 4.45: (0,i) G_u
    H_z_.leftCols(n) = d.C;        // Rupp Eq. 4.46: C_x = H
    H_z_.col(n) = d.D.col(index);  // C_theta = 0 for D = 0 (Eq. 4.46)
    D_z_.col(index).setZero();
    Gv_ = G_z_.topRows(n);
  } else {
    G_z_.topRows(n) = d.Gamma;  // Rupp Eq. 4.56
    H_z_.leftCols(n) = d.C;
    H_z_.row(index).setZero();  // Rupp Eq. 4.57: C_x = (i,0) H
    H_z_(index, n) = 1.0;       // Rupp Eq. 4.57: C_theta = e_i
    D_z_.row(index).setZero();
    Gv_ = d.Gamma;
  }
}

Eigen::VectorXd FailureParameterModel::f(const Eigen::VectorXd& z, const Eigen::VectorXd& u) const {
  const Eigen::Index n = F_z_.rows() - 1;
  const Eigen::VectorXd x = z.head(n);
  const double theta = z(n);
  Eigen::VectorXd out(n + 1);
  const Eigen::MatrixXd F = F_z_.topLeftCorner(n, n);
  const Eigen::MatrixXd G = G_z_.topRows(n);  // G with column i zeroed for an actuator
  if (kind_ == FailureParameterKind::actuator_position) {
    // Rupp Eq. 4.38: F x + G_u (I - sigma_A) u + G_u sigma_A u_bar
    out.head(n) = F * x + G * u + F_z_.block(0, n, n, 1) * theta;
  } else {
    out.head(n) = F * x + G * u;  // Rupp Eq. 4.52
  }
  out(n) = theta;  // Rupp Eq. 4.41 / 4.52
  return out;
}

Eigen::VectorXd FailureParameterModel::h(const Eigen::VectorXd& z, const Eigen::VectorXd& u) const {
  const Eigen::Index n = F_z_.rows() - 1;
  // Rupp Eq. 4.46 / 4.49: both are linear in z
  return H_z_.leftCols(n) * z.head(n) + H_z_.col(n) * z(n) + D_z_ * u;
}

FailureEkf::FailureEkf(FailureParameterModel model, Params params)
    : model_(std::move(model)), params_(std::move(params)) {
  const Eigen::Index n = model_.states();
  const Eigen::Index p = model_.H_z().rows();
  const Eigen::Index nv = model_.Gv().cols();
  require(params_.Rv.rows() == nv && params_.Rv.cols() == nv, "FailureEkf", "Rv",
          std::to_string(nv) + "x" + std::to_string(nv));
  require(params_.Rr.rows() == p && params_.Rr.cols() == p &&
              Eigen::LLT<Eigen::MatrixXd>(params_.Rr).info() == Eigen::Success,
          "FailureEkf", "Rr", "a positive definite " + std::to_string(p) + "x" + std::to_string(p));
  require(params_.Sigma10.rows() == n && params_.Sigma10.cols() == n, "FailureEkf", "Sigma10",
          std::to_string(n) + "x" + std::to_string(n));
  require(params_.Sigma30 > 0.0, "FailureEkf", "Sigma30", "> 0");
  require(params_.Qp >= 0.0, "FailureEkf", "Qp", ">= 0");
  require(params_.jump_window_steps >= 0, "FailureEkf", "jump_window_steps", ">= 0 (0 = off)");
  require(params_.jump_tail > 0.0 && params_.jump_tail < 1.0, "FailureEkf", "jump_tail",
          "in (0, 1)");
  require(params_.jump_qp > 0.0, "FailureEkf", "jump_qp", "> 0");
  jump_bound_ = std::numeric_limits<double>::infinity();
  if (params_.jump_window_steps > 0) {
    jump_bound_ = numerics::chi_square_quantile_upper(
        static_cast<double>(p * params_.jump_window_steps), params_.jump_tail);
    window_.assign(static_cast<std::size_t>(params_.jump_window_steps), 0.0);
  }
  if (params_.z0.size() == 0) params_.z0 = Eigen::VectorXd::Zero(n + 1);
  require(params_.z0.size() == n + 1, "FailureEkf", "z0", std::to_string(n + 1) + " entries");
  GvRvGvT_ = Eigen::MatrixXd::Zero(n + 1, n + 1);
  GvRvGvT_.topLeftCorner(n, n) = model_.Gv() * params_.Rv * model_.Gv().transpose();
  if (params_.Qx.size() != 0) {
    require(params_.Qx.rows() == n && params_.Qx.cols() == n, "FailureEkf", "Qx",
            "empty or " + std::to_string(n) + "x" + std::to_string(n));
    GvRvGvT_.topLeftCorner(n, n) += params_.Qx;
  }
  z_pred_ = params_.z0;
  S_pred_ = Eigen::MatrixXd::Zero(n + 1, n + 1);
  S_pred_.topLeftCorner(n, n) = params_.Sigma10;  // Rupp Eq. 4.61
  S_pred_(n, n) = params_.Sigma30;
  z_filt_ = z_pred_;
  S_filt_ = S_pred_;
  r_ = Eigen::VectorXd::Zero(p);
  Q_ = params_.Rr;
}

void FailureEkf::update(const Eigen::VectorXd& y, const Eigen::VectorXd& u) {
  const Eigen::MatrixXd Hz = model_.H_z();
  const Eigen::MatrixXd HS = Hz * S_pred_;
  Q_ = HS * Hz.transpose() + params_.Rr;  // Rupp Eq. 4.20
  const Eigen::LLT<Eigen::MatrixXd> llt(Q_);
  const Eigen::MatrixXd L = llt.solve(HS).transpose();  // Rupp Eq. 4.19
  r_ = y - model_.h(z_pred_, u);
  log_density_ = numerics::gaussian_log_density(r_, llt);  // Rupp Eq. 3.31
  z_filt_ = z_pred_ + L * r_;                              // Rupp Eq. 4.17
  const Eigen::Index nz = z_pred_.size();
  const Eigen::MatrixXd I_LH = Eigen::MatrixXd::Identity(nz, nz) - L * Hz;
  // Rupp Eq. 4.18 (Joseph form); its parameter block is Eq. 4.60 without Q_p
  S_filt_ = I_LH * S_pred_ * I_LH.transpose() + L * params_.Rr * L.transpose();
  nis_ = llt.matrixL().solve(r_).squaredNorm();  // r^T Q^-1 r
  S_filt_(nz - 1, nz - 1) += params_.Qp;         // Rupp Eq. 4.60 pseudo-noise
  jumped_ = jump_test();
  if (jumped_) {
    S_filt_(nz - 1, nz - 1) += params_.jump_qp;  // the jump rule: Q_p inflated for this step
    ++jumps_;
  }
}

bool FailureEkf::jump_test() {
  if (window_.empty()) return false;
  window_[window_next_] = nis_;
  window_next_ = (window_next_ + 1) % window_.size();
  window_count_ = std::min(window_count_ + 1, window_.size());
  if (window_count_ < window_.size()) return false;
  double sum = 0.0;  // summed afresh each step: no drift of a running sum
  for (const double v : window_) sum += v;
  if (sum <= jump_bound_) return false;
  window_count_ = 0;  // the evidence that triggered is spent: the next test needs a new window
  window_next_ = 0;
  return true;
}

void FailureEkf::predict(const Eigen::VectorXd& u) {
  z_pred_ = model_.f(z_filt_, u);  // Rupp Eq. 4.21 (R_vr = 0)
  const Eigen::MatrixXd Fz = model_.F_z();
  S_pred_ = Fz * S_filt_ * Fz.transpose() + GvRvGvT_;  // Rupp Eq. 4.22 (R_vr = 0)
}

}  // namespace fdisim::diagnosis
