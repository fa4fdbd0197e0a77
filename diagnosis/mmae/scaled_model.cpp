// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/scaled_model.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace fdisim::diagnosis {

ScaledModel::ScaledModel(const numerics::LinearModel& physical, const Normalization& scaling,
                         const std::string& what)
    : physical_(numerics::validated(physical, what + ": model")),
      scaling_(validated(scaling, physical_)),
      normalized_(diagnosis::normalized(physical_, scaling_)) {}

Eigen::VectorXd ScaledModel::input_to_normalized(const Eigen::VectorXd& u) const {
  return (u - physical_.u_op).cwiseQuotient(scaling_.u_scale);
}

Eigen::VectorXd ScaledModel::output_to_normalized(const Eigen::VectorXd& y) const {
  return (y - physical_.y_op).cwiseQuotient(scaling_.y_scale);
}

Eigen::VectorXd ScaledModel::state_to_physical(const Eigen::VectorXd& x_n) const {
  return physical_.x_op + scaling_.x_scale.cwiseProduct(x_n);
}

double ScaledModel::input_to_physical(int i, double u_n) const {
  return physical_.u_op(i) + scaling_.u_scale(i) * u_n;
}

double ScaledModel::output_to_physical(int i, double y_n) const {
  return physical_.y_op(i) + scaling_.y_scale(i) * y_n;
}

bool ScaledModel::accepts(const Eigen::VectorXd& u, const Eigen::VectorXd& y) const {
  return u.size() == physical_.inputs() && y.size() == physical_.outputs() && u.allFinite() &&
         y.allFinite();
}

void ScaledModel::check_indices(const std::vector<int>& indices, int limit, const std::string& what,
                                const char* field) {
  for (std::size_t a = 0; a < indices.size(); ++a) {
    const int i = indices[a];
    const bool repeated = std::find(indices.begin(), indices.begin() + static_cast<long>(a), i) !=
                          indices.begin() + static_cast<long>(a);
    if (i < 0 || i >= limit || repeated) {
      std::ostringstream msg;
      msg << what << ": " << field << ": expected distinct indices below " << limit << ", found "
          << i;
      throw std::invalid_argument(msg.str());
    }
  }
}

}  // namespace fdisim::diagnosis
