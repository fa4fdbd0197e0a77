// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "diagnosis/mmae/model_variants.h"

namespace fdisim::diagnosis {

/// A physical LinearModel with its normalisation: the banks run in normalised deviation
/// coordinates (Rupp Sec. 3.5, App. A.9) and talk to the outside in physical absolute units.
class ScaledModel {
 public:
  ScaledModel(const numerics::LinearModel& physical, const Normalization& scaling,
              const std::string& what);

  const numerics::LinearModel& physical() const { return physical_; }
  const numerics::LinearModel& normalized() const { return normalized_; }
  const Normalization& scaling() const { return scaling_; }

  /// u_n = T_u^-1 (u - u_op), y_n = T_y^-1 (y - y_op)
  Eigen::VectorXd input_to_normalized(const Eigen::VectorXd& u) const;
  Eigen::VectorXd output_to_normalized(const Eigen::VectorXd& y) const;
  /// x = x_op + T_x x_n
  Eigen::VectorXd state_to_physical(const Eigen::VectorXd& x_n) const;
  double input_to_physical(int i, double u_n) const;
  double output_to_physical(int i, double y_n) const;

  /// True if u and y have the model's sizes and finite entries.
  bool accepts(const Eigen::VectorXd& u, const Eigen::VectorXd& y) const;

  /// Throws std::invalid_argument naming `what` and `field` unless the indices are distinct and
  /// below `limit`.
  static void check_indices(const std::vector<int>& indices, int limit, const std::string& what,
                            const char* field);

 private:
  numerics::LinearModel physical_;
  Normalization scaling_;
  numerics::LinearModel normalized_;
};

}  // namespace fdisim::diagnosis
