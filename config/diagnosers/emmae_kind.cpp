// SPDX-License-Identifier: MIT
// Kind `emmae`: Rupp ch. 4, the bank whose failure hypotheses are EKFs estimating the stuck
// position or the failed sensor's output (diagnosis/mmae, docs/schemes/emmae.md).
#include "config/diagnosers/mmae_kind.h"

#include <optional>
#include <utility>

#include "config/diagnosers/mmae_setup.h"
#include "diagnosis/mmae/mmae_diagnoser.h"

namespace fdisim::config {
namespace {

using Params = mmae_setup::BankKindParams<diagnosis::Emmae::Params, diagnosis::EmmaeQp>;

using Built = mmae_setup::BuiltBank<diagnosis::Emmae::Params>;

// The bank's Params from the kind's params; nullopt while only validating.
std::optional<Built> emmae_params(MapReader& params, const DiagnoserContext& context) {
  Params k;
  std::optional<Built> b = mmae_setup::read_bank(params, context, k, mmae_setup::emmae_presets());
  if (!b) return b;
  for (int i : b->bank.actuator_inputs) b->params.actuators.push_back({i, k.extra.actuators});
  for (int i : b->bank.sensor_outputs) b->params.sensors.push_back({i, k.extra.sensors});
  return b;
}

}  // namespace

DiagnoserKind emmae_kind() {
  DiagnoserKind kind;
  kind.kind = "emmae";
  kind.description = "EMMAE: EKF bank, lock-in-place position and sensor output (Rupp ch. 4)";
  kind.make = [](MapReader& params,
                 const DiagnoserContext& context) -> std::unique_ptr<diagnosis::Diagnoser> {
    std::optional<Built> b = emmae_params(params, context);
    if (!b) return nullptr;
    return std::make_unique<diagnosis::EmmaeDiagnoser>(std::move(b->params), std::move(b->bank.map),
                                                       std::move(b->bank.targets));
  };
  kind.names = [](MapReader& params, const DiagnoserContext& context) {
    std::optional<Built> b = emmae_params(params, context);
    return diagnosis::EmmaeDiagnoser::names(b.value().params, std::move(b->bank.targets));
  };
  kind.plots = mmae_setup::probability_plots();
  kind.params = table_params(mmae_setup::emmae_presets());
  for (const DiagnoserPlot& p : mmae_setup::parameter_plots()) kind.plots.push_back(p);
  return kind;
}

}  // namespace fdisim::config
