// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "diagnosis/diagnoser.h"
#include "diagnosis/smac_fdi/smac_fdi.h"

namespace fdisim::diagnosis::smac_fdi {

/// SmacFdi behind the simulator's Diagnoser contract (diagnosis/diagnoser.h). Targets are the
/// aircraft's surfaces (SmacFdi isolates actuators only). The commands it watches are the
/// autopilot's (Observation::command_rad); its excitation goes out in the Verdict and the plant
/// adds it to the surface's command until the next diagnoser step.
class SmacFdiDiagnoser final : public Diagnoser {
 public:
  /// `params` as from smac_fdi_params(); `initial_command_rad` is used until the autopilot has
  /// issued a command (e.g. the trim deflections), one entry per surface.
  SmacFdiDiagnoser(SmacFdi::Params params, model::SurfaceVector initial_command_rad);
  /// Its targets (the aircraft's surfaces) and signals, from the params alone.
  static DiagnoserNames names(const SmacFdi::Params& params);

  const std::vector<std::string>& target_names() const override { return targets_; }
  const std::vector<std::string>& signal_names() const override { return signals_; }
  void step(const Observation& in, Verdict& out) override;

  const SmacFdi& fdi() const { return fdi_; }

 private:
  SmacFdi fdi_;
  model::SurfaceVector initial_command_rad_;
  std::vector<std::string> targets_;
  std::vector<std::string> signals_;
};

}  // namespace fdisim::diagnosis::smac_fdi
