// SPDX-License-Identifier: MIT
#include "numerics/kalman_filter.h"

#include <sstream>
#include <stdexcept>

#include "numerics/gaussian.h"

namespace fdisim::numerics {
namespace {

void require(bool ok, const char* field, const std::string& expected) {
  if (ok) return;
  std::ostringstream msg;
  msg << "KalmanFilter: " << field << ": expected " << expected;
  throw std::invalid_argument(msg.str());
}

}  // namespace

KalmanFilter::KalmanFilter(Params params) : params_(std::move(params)) {
  const DiscreteModel& d = params_.model;
  const Eigen::Index n = d.Phi.rows();
  const Eigen::Index m = d.Gamma.cols();
  const Eigen::Index p = d.C.rows();
  require(n > 0 && d.Phi.cols() == n, "model.Phi", "a non-empty square matrix");
  require(d.Gamma.rows() == n, "model.Gamma", std::to_string(n) + " rows");
  require(d.C.cols() == n && p > 0, "model.C", std::to_string(n) + " columns");
  if (d.D.size() == 0) params_.model.D = Eigen::MatrixXd::Zero(p, m);
  require(params_.model.D.rows() == p && params_.model.D.cols() == m, "model.D",
          std::to_string(p) + "x" + std::to_string(m));
  if (params_.Gv.size() == 0) params_.Gv = d.Gamma;
  require(params_.Gv.rows() == n, "Gv", std::to_string(n) + " rows");
  const Eigen::Index nv = params_.Gv.cols();
  require(params_.Rv.rows() == nv && params_.Rv.cols() == nv, "Rv",
          std::to_string(nv) + "x" + std::to_string(nv));
  require(params_.Rr.rows() == p && params_.Rr.cols() == p, "Rr",
          std::to_string(p) + "x" + std::to_string(p));
  require(Eigen::LLT<Eigen::MatrixXd>(params_.Rr).info() == Eigen::Success, "Rr",
          "a positive definite matrix");
  require(params_.Sigma0.rows() == n && params_.Sigma0.cols() == n, "Sigma0",
          std::to_string(n) + "x" + std::to_string(n));
  if (params_.x0.size() == 0) params_.x0 = Eigen::VectorXd::Zero(n);
  require(params_.x0.size() == n, "x0", std::to_string(n) + " entries");
  GvRvGvT_ = params_.Gv * params_.Rv * params_.Gv.transpose();
  x_pred_ = params_.x0;      // Rupp Eq. 3.12: xhat(0|-1) = xi_bar
  S_pred_ = params_.Sigma0;  // Rupp Eq. 3.13: Sigma(0|-1) = Sigma0
  x_filt_ = x_pred_;
  S_filt_ = S_pred_;
  L_ = Eigen::MatrixXd::Zero(n, p);
  r_ = Eigen::VectorXd::Zero(p);
  Q_ = params_.Rr;
}

void KalmanFilter::update(const Eigen::VectorXd& y, const Eigen::VectorXd& u) {
  const DiscreteModel& d = params_.model;
  const Eigen::MatrixXd CS = d.C * S_pred_;
  Q_ = CS * d.C.transpose() + params_.Rr;  // Rupp Eq. 3.15
  const Eigen::LLT<Eigen::MatrixXd> llt(Q_);
  L_ = llt.solve(CS).transpose();  // Rupp Eq. 3.14: L = Sigma C^T Q^-1 (Sigma, Q symmetric)
  r_ = y - d.C * x_pred_ - d.D * u;
  log_density_ = gaussian_log_density(r_, llt);  // Rupp Eq. 3.31
  nis_ = llt.matrixL().solve(r_).squaredNorm();  // r^T Q^-1 r
  x_filt_ = x_pred_ + L_ * r_;                   // Rupp Eq. 3.12
  const Eigen::Index n = d.Phi.rows();
  const Eigen::MatrixXd I_LH = Eigen::MatrixXd::Identity(n, n) - L_ * d.C;
  // Rupp Eq. 3.13 (Joseph form)
  S_filt_ = I_LH * S_pred_ * I_LH.transpose() + L_ * params_.Rr * L_.transpose();
}

void KalmanFilter::predict(const Eigen::VectorXd& u) {
  const DiscreteModel& d = params_.model;
  x_pred_ = d.Phi * x_filt_ + d.Gamma * u;                   // Rupp Eq. 3.16 with R_vr = 0
  S_pred_ = d.Phi * S_filt_ * d.Phi.transpose() + GvRvGvT_;  // Rupp Eq. 3.17 with R_vr = 0
}

void KalmanFilter::set_prediction(const Eigen::VectorXd& x_pred,
                                  const Eigen::MatrixXd& Sigma_pred) {
  x_pred_ = x_pred;
  S_pred_ = Sigma_pred;
}

}  // namespace fdisim::numerics
