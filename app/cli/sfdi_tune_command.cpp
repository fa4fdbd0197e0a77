// SPDX-License-Identifier: MIT
#include "app/cli/sfdi_tune_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "app/harness/harness.h"
#include "config/config_error.h"
#include "diagnosis/sfdi/sfdi_observer.h"
#include "diagnosis/sfdi/weight_tuner.h"
#include "diagnosis/sfdi/weights_file.h"

namespace fdisim::cli {
namespace {

namespace sfdi = diagnosis::sfdi;

const char* const kChannels[sfdi::kOutputs] = {"airspeed", "alpha", "beta", "p", "q",
                                               "r",        "ax",    "ay",   "az"};

void check(const SfdiTuneOptions& o) {
  if (o.scenarios.empty()) throw std::invalid_argument("sfdi-tune: expected a scenario");
  if (o.runs < 1) throw std::invalid_argument("sfdi-tune: --runs must be >= 1");
  if (!(o.margin > 0.0 && o.margin <= 1.0)) {
    throw std::invalid_argument("sfdi-tune: --margin must be in (0, 1]");
  }
}

// Adds the armed samples of one run's diagnosis_<name>.csv to the tuner.
void add_run(const harness::Result& r, const SfdiTuneOptions& o, const std::string& what,
             sfdi::WeightTuner& tuner) {
  if (r.scenario.faults.size() != 0) {
    throw std::invalid_argument("sfdi-tune: " + what + " has faults; tuning needs fault-free runs");
  }
  const auto table = r.signals.find("diagnosis_" + o.diagnoser);
  if (table == r.signals.end()) {
    throw std::invalid_argument("sfdi-tune: " + what + " has no diagnoser named " + o.diagnoser);
  }
  const std::vector<double> armed = table->second.column("armed");
  std::vector<std::vector<double>> filtered;
  for (const char* c : kChannels)
    filtered.push_back(table->second.column(std::string("filtered.") + c));
  for (std::size_t k = 0; k < armed.size(); ++k) {
    if (armed[k] < 0.5) continue;  // warm-up: neither tuned on nor judged
    sfdi::OutputVector x;
    for (int i = 0; i < sfdi::kOutputs; ++i) x[i] = filtered[static_cast<std::size_t>(i)][k];
    tuner.add(x);  // held values repeat between observer steps; a max is unchanged by that
  }
}

}  // namespace

std::string sfdi_tune(const SfdiTuneOptions& o,
                      const std::function<void(int, int, const std::string&)>& progress) {
  check(o);
  sfdi::WeightTuner tuner;
  std::ostringstream runs;
  const int total = static_cast<int>(o.scenarios.size()) * o.runs;
  int done = 0;
  for (const std::string& path : o.scenarios) {
    for (int i = 0; i < o.runs; ++i) {
      harness::Overrides ov;
      ov.seed = o.seed + static_cast<std::uint64_t>(i);
      const std::string what =
          std::filesystem::path(path).filename().string() + " seed " + std::to_string(*ov.seed);
      if (progress) progress(done, total, what);
      add_run(harness::run_scenario(path, ov), o, what, tuner);
      runs << "run: " << what << "\n";
      ++done;
    }
  }
  const sfdi::SfdiWeights w = tuner.solve(o.margin);  // SFDI Eq. (10), exact (weight_tuner.h)
  std::ostringstream comment;
  comment << runs.str() << "fdisim sfdi-tune: " << total << " fault-free runs, margin " << o.margin
          << ", " << tuner.samples() << " samples\nmax |r_bar_i|:";
  for (int i = 0; i < sfdi::kOutputs; ++i) comment << " " << tuner.max_abs()[i];
  std::ostringstream text;
  sfdi::write_weights(text, w, comment.str());
  return text.str();
}

void add_sfdi_tune_command(CLI::App& app) {
  auto opts = std::make_shared<SfdiTuneOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sfdi-tune",
      "Tune the SFDI observer's weights L_i (SFDI Sec. 5.1, Eq. 10): run fault-free scenarios\n"
      "(turbulence, sensor noise; the diagnoser's model uncertainty from its params) in this\n"
      "process, take the max |r_bar_i| of the moving-averaged residuals after warm-up and write\n"
      "L_i = margin / max |r_bar_i|, the file an `sfdi` diagnoser reads (params.weights), e.g.\n"
      "  fdisim sfdi-tune deploy/sfdi/sfdi-tune.yaml --out deploy/sfdi/weights.txt");
  cmd->add_option("scenarios", opts->scenarios, "Fault-free scenarios with an sfdi diagnoser")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", opts->out, "Weights file to write")->required();
  cmd->add_option("--runs", opts->runs, "Runs per scenario (seeds --seed, --seed + 1, ...)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", opts->seed, "Seed of the first run of each scenario");
  cmd->add_option("--margin", opts->margin, "L_i = margin / max |r_bar_i|, in (0, 1]");
  cmd->add_option("--diagnoser", opts->diagnoser, "Instance name of the sfdi diagnoser");
  cmd->callback([opts]() {
    std::string text;
    try {
      text = sfdi_tune(*opts, [](int i, int n, const std::string& what) {
        std::cerr << "sfdi-tune: run " << (i + 1) << "/" << n << ": " << what << "\n";
      });
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("sfdi-tune", e.what());
    } catch (const config::ConfigError& e) {
      throw CLI::ValidationError("sfdi-tune", e.what());
    }
    std::ofstream out(opts->out, std::ios::binary);
    out << text;
    if (!out) throw CLI::ValidationError("sfdi-tune", "cannot write " + opts->out);
    std::cout << text << "wrote " << opts->out << "\n";
    throw CLI::Success();
  });
}

}  // namespace fdisim::cli
