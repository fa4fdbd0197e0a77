// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/hypothesis_probabilities.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fdisim::diagnosis {
namespace {

void check(const Eigen::VectorXd& p0, double floor) {
  std::ostringstream msg;
  if (!(floor >= 0.0) || !(floor * static_cast<double>(p0.size()) < 1.0)) {
    msg << "HypothesisProbabilities: floor: expected >= 0 and floor * " << p0.size()
        << " < 1, found " << floor;
  } else if (p0.size() == 0) {
    msg << "HypothesisProbabilities: p0: expected at least one hypothesis";
  } else if (std::abs(p0.sum() - 1.0) > 1e-9 || (p0.array() < floor - 1e-15).any()) {
    msg << "HypothesisProbabilities: p0: expected entries >= floor summing to 1, found sum "
        << p0.sum() << " min " << p0.minCoeff();
  } else {
    return;
  }
  throw std::invalid_argument(msg.str());
}

}  // namespace

HypothesisProbabilities::HypothesisProbabilities(Eigen::VectorXd p0, double floor)
    : p_(std::move(p0)), floor_(floor) {
  check(p_, floor_);
}

void HypothesisProbabilities::reset(const Eigen::VectorXd& p0) {
  check(p0, floor_);
  p_ = p0;
}

Eigen::VectorXd HypothesisProbabilities::apply_floor(const Eigen::VectorXd& q, double floor) {
  const Eigen::Index n = q.size();
  std::vector<bool> floored(static_cast<std::size_t>(n), false);
  Eigen::VectorXd p = q / q.sum();
  for (Eigen::Index pass = 0; pass <= n; ++pass) {
    bool changed = false;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!floored[static_cast<std::size_t>(k)] && !(p(k) >= floor)) {
        floored[static_cast<std::size_t>(k)] = true;
        changed = true;
      }
    }
    if (!changed) break;
    double free_mass = 1.0;
    double free_sum = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (floored[static_cast<std::size_t>(k)]) {
        free_mass -= floor;
      } else {
        free_sum += q(k);
      }
    }
    for (Eigen::Index k = 0; k < n; ++k) {
      p(k) = floored[static_cast<std::size_t>(k)] ? floor : q(k) * free_mass / free_sum;
    }
  }
  return p;
}

const Eigen::VectorXd& HypothesisProbabilities::update(const Eigen::VectorXd& log_density) {
  const Eigen::Index n = p_.size();
  Eigen::VectorXd log_post(n);
  double max_log = -std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < n; ++k) {
    log_post(k) = log_density(k) + std::log(p_(k));  // numerator of Rupp Eq. 3.30
    if (log_post(k) > max_log) max_log = log_post(k);
  }
  // Every density -inf (all filters broken, or all NaN): keep the previous probabilities.
  if (!std::isfinite(max_log)) return p_;
  Eigen::VectorXd q(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    q(k) = std::isnan(log_post(k)) ? 0.0 : std::exp(log_post(k) - max_log);
  }
  p_ = apply_floor(q, floor_);  // Rupp Eq. 3.30 normalisation, then the lower limit
  return p_;
}

Eigen::VectorXd initial_probabilities(int size, int nf, double p_failure) {
  if (size < 1 || nf < 0 || nf >= size || !(p_failure >= 0.0) || !(p_failure * (size - 1) < 1.0)) {
    std::ostringstream msg;
    msg << "initial_probabilities: expected 0 <= nf < size and (size - 1) * p_failure < 1, "
        << "found size " << size << " nf " << nf << " p_failure " << p_failure;
    throw std::invalid_argument(msg.str());
  }
  Eigen::VectorXd p = Eigen::VectorXd::Constant(size, p_failure);
  p(nf) = 1.0 - p_failure * (size - 1);  // Rupp Eq. 3.40
  return p;
}

}  // namespace fdisim::diagnosis
