// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "components/sample_checks.h"
#include "control/mrac/mrac.h"
#include "fdisim_diagnosis.h"
#include "fdisim_msgs.h"
#include "runtime/component.h"

namespace fdisim::components {

/// MRAC reconfiguration of one surface group (Rupp ch. 2, equal actuation, Fig. 3).
/// Consumes sensor_readings (same step): the sensed pitch attitude. Its reference r is the
/// scenario's pitch reference (hold, step or sine, a deviation from the trim pitch).
/// Produces mrac_commands (msg::ActuatorCommands: trim + v0 on every surface of the group,
/// the other entries 0 and ignored; the plant applies them on the next step instead of the
/// autopilot's for those surfaces) and diagnosis.mrac (msg::Diagnosis: no verdict, the
/// signals r, y, then Mrac::signal_names(), so that the recorder writes them).
class MracComponent final : public runtime::Component {
 public:
  struct Params {
    control::mrac::Mrac::Params mrac;
    std::vector<int> group_surfaces;          ///< indices in aircraft order
    std::vector<double> trim_deflection_rad;  ///< per aircraft surface
    double trim_pitch_rad = 0.0;
    std::string reference = "hold";  ///< hold, step, sine
    double amplitude_rad = 0.0;
    double start_s = 0.0;
    double omega_radps = 0.1;
    std::int64_t dt_ns = 5'000'000;          ///< base step
    double min_rad = -0.35, max_rad = 0.35;  ///< command limits of the group
  };

  MracComponent(Params params, int rate_divider = 1);

  static runtime::ComponentDecl declaration(int rate_divider);

  /// Names of the recorded signals (r, y, then Mrac::signal_names()).
  std::vector<std::string> signal_names() const;
  /// r at base step k [rad, deviation from trim pitch].
  double reference_at(std::int64_t k) const;

  void connect(runtime::Ports& ports) override;
  void step(std::int64_t k) override;

  const control::mrac::Mrac& mrac() const { return mrac_; }

 private:
  Params p_;
  control::mrac::Mrac mrac_;
  runtime::Input<msg::SensorReadings> readings_in_;
  runtime::Output<msg::ActuatorCommands> commands_out_;
  runtime::Output<msg::Diagnosis> signals_out_;
  msg::ActuatorCommands commands_msg_;
  msg::Diagnosis signals_msg_;
  CommandLimits limits_;  ///< the group's travel on every surface, for the check of every command
  std::vector<std::string> signal_names_;
};

}  // namespace fdisim::components
