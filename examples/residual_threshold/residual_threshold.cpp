// SPDX-License-Identifier: MIT
// An FDI scheme in one file, loaded by fdisim as a plugin (docs/EXTENDING.md): in straight and
// level flight the body rates stay near zero, so a rate gyro whose low-passed reading stays
// beyond a threshold is declared faulty.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "config/diagnoser_kinds.h"
#include "config/plugins.h"
#include "diagnosis/diagnoser.h"

namespace {

using fdisim::diagnosis::Observation;
using fdisim::diagnosis::Verdict;

class ResidualThreshold final : public fdisim::diagnosis::Diagnoser {
 public:
  struct Params {
    double dt_s = 0.02;                           // diagnoser step [s]
    double time_constant_s = 1.0;                 // low-pass of each rate [s]
    double threshold_radps = 2.0 * M_PI / 180.0;  // on the low-passed rate [rad/s]
    int confirm_steps = 10;                       // beyond the threshold this many steps in a row
  };

  explicit ResidualThreshold(Params p) : p_(p), alpha_(p.dt_s / (p.time_constant_s + p.dt_s)) {}

  const std::vector<std::string>& target_names() const override { return targets_; }
  const std::vector<std::string>& signal_names() const override { return signals_; }

  void step(const Observation& in, Verdict& out) override {
    out.fault_detected = false;
    out.isolated = -1;
    for (int axis = 0; axis < 3; ++axis) {
      filtered_[axis] += alpha_ * (in.gyro_B_radps[axis] - filtered_[axis]);
      count_[axis] = std::abs(filtered_[axis]) > p_.threshold_radps ? count_[axis] + 1 : 0;
      out.signals[static_cast<std::size_t>(axis)] = filtered_[axis];
      if (count_[axis] >= p_.confirm_steps) {
        out.fault_detected = true;
        if (out.isolated < 0) out.isolated = axis;
      }
    }
    out.signals[3] = p_.threshold_radps;
  }

 private:
  Params p_;
  double alpha_;
  double filtered_[3] = {0.0, 0.0, 0.0};
  int count_[3] = {0, 0, 0};
  std::vector<std::string> targets_{"p", "q", "r"};
  std::vector<std::string> signals_{"p_lowpass_radps", "q_lowpass_radps", "r_lowpass_radps",
                                    "threshold_radps"};
};

// The params table: the kind's reader, `fdisim describe residual_threshold --scenario FILE` and
// the run's diagnoser_params.yaml all walk it (fields/field.h).
template <class V>
void visit_fields(V& v, ResidualThreshold::Params& p) {
  v.field({"time_constant_s", "s", "low-pass of each rate", fdisim::fields::positive()},
          p.time_constant_s);
  v.field(fdisim::fields::Field{"threshold_deg_s", "deg/s", "on the low-passed rate",
                                fdisim::fields::positive()}
              .scaled(M_PI / 180.0),
          p.threshold_radps);
  v.field({"confirm_steps", "diagnoser steps", "beyond the threshold this many steps in a row",
           fdisim::fields::at_least(1)},
          p.confirm_steps);
}

}  // namespace

FDISIM_PLUGIN {
  namespace config = fdisim::config;
  config::DiagnoserKind kind;
  kind.kind = "residual_threshold";
  kind.description = "example plugin: low-passed p, q, r against a threshold";
  kind.make =
      [](config::MapReader& params,
         const config::DiagnoserContext& context) -> std::unique_ptr<fdisim::diagnosis::Diagnoser> {
    ResidualThreshold::Params p;
    config::read_fields(params, p);
    params.finish();
    if (!context.trim) return nullptr;  // validation only
    p.dt_s = static_cast<double>(context.dt_ns()) * 1e-9;
    return std::make_unique<ResidualThreshold>(p);
  };
  kind.params = config::table_params(ResidualThreshold::Params{});
  kind.plots = {{"low-passed rates [deg/s]",
                 {"p_lowpass_radps", "q_lowpass_radps", "r_lowpass_radps", "threshold_radps"},
                 180.0 / M_PI}};
  config::register_diagnoser_kind(std::move(kind));
}
