// SPDX-License-Identifier: MIT
// Kind `mmae`: Rupp ch. 3, the bank of Kalman filters with Bayesian hypothesis testing
// (diagnosis/mmae, docs/schemes/mmae.md).
#include "config/diagnosers/mmae_kind.h"

#include <optional>
#include <utility>

#include "config/diagnosers/mmae_setup.h"
#include "diagnosis/mmae/mmae_diagnoser.h"

namespace fdisim::config {
namespace {

using Built = mmae_setup::BuiltBank<diagnosis::Mmae::Params>;

// The bank's Params from the kind's params; nullopt while only validating.
std::optional<Built> mmae_params(MapReader& params, const DiagnoserContext& context) {
  mmae_setup::BankKindParams<diagnosis::Mmae::Params> k;
  std::optional<Built> b = mmae_setup::read_bank(params, context, k, mmae_setup::mmae_presets());
  if (!b) return b;
  b->params.monitored_actuators = b->bank.actuator_inputs;
  b->params.monitored_sensors = b->bank.sensor_outputs;
  return b;
}

}  // namespace

DiagnoserKind mmae_kind() {
  DiagnoserKind kind;
  kind.kind = "mmae";
  kind.description = "MMAE: Kalman filter bank, hard actuator/sensor failures (Rupp ch. 3)";
  kind.make = [](MapReader& params,
                 const DiagnoserContext& context) -> std::unique_ptr<diagnosis::Diagnoser> {
    std::optional<Built> b = mmae_params(params, context);
    if (!b) return nullptr;
    return std::make_unique<diagnosis::MmaeDiagnoser>(std::move(b->params), std::move(b->bank.map),
                                                      std::move(b->bank.targets));
  };
  kind.names = [](MapReader& params, const DiagnoserContext& context) {
    std::optional<Built> b = mmae_params(params, context);
    return diagnosis::MmaeDiagnoser::names(b.value().params, std::move(b->bank.targets));
  };
  kind.plots = mmae_setup::probability_plots();
  kind.params = table_params(mmae_setup::mmae_presets());
  return kind;
}

}  // namespace fdisim::config
