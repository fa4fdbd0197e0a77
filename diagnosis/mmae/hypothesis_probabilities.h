// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Dense>

namespace fdisim::diagnosis {

/// Hypothesis-conditional probabilities of Rupp Eq. 3.30 with the lower limit of Sec. 3.5.
///
/// update() takes ln f_k of Eq. 3.31 for every hypothesis. The Bayes update is done in the
/// log domain, p_k ∝ exp(ln f_k + ln p_k - max_j(ln f_j + ln p_j)), which is Eq. 3.30 exactly
/// but cannot underflow. Then the floor: every probability below `floor` is set to `floor`
/// and the others are scaled so that the sum stays 1 (repeated until no scaled one falls
/// below the floor), so a hypothesis never dies (Rupp Sec. 3.5: "the probabilities should not
/// go below a given limit").
class HypothesisProbabilities {
 public:
  /// p0: initial probabilities (sum 1, each >= floor); floor * size < 1.
  HypothesisProbabilities(Eigen::VectorXd p0, double floor);

  const Eigen::VectorXd& update(const Eigen::VectorXd& log_density);
  void reset(const Eigen::VectorXd& p0);

  const Eigen::VectorXd& p() const { return p_; }
  double floor() const { return floor_; }

  /// The floor rule on its own (exposed for tests): q >= 0 with a positive sum.
  static Eigen::VectorXd apply_floor(const Eigen::VectorXd& q, double floor);

 private:
  Eigen::VectorXd p_;
  double floor_;
};

/// Rupp Eq. 3.39-3.40: every failure hypothesis starts at p_failure, the no-failure hypothesis
/// (index nf) at 1 - (size - 1) p_failure.
Eigen::VectorXd initial_probabilities(int size, int nf, double p_failure);

}  // namespace fdisim::diagnosis
