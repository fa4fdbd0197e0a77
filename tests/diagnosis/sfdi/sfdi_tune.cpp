// SPDX-License-Identifier: MIT
// sfdi_tune: the threshold tuning of SFDI Sec. 5.1. Runs fault-free closed-loop flights
// (turbulence, model uncertainty, sensor noise), collects the moving-averaged integrator
// outputs and writes the weights L_i of Eq. (10) to a plain-text file.
//
//   sfdi_tune OUT_FILE [--runs N] [--duration S] [--seed S] [--margin M]
//             [--uncertainty U] [--w20 W] [--variant kfi|kf]

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "diagnosis/sfdi/weights_file.h"
#include "sfdi_harness.h"

using namespace fdisim;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: sfdi_tune OUT_FILE [--runs N] [--duration S] [--seed S] [--margin M]"
                 " [--uncertainty U] [--w20 W] [--variant kfi|kf]\n";
    return 2;
  }
  const std::string out = argv[1];
  sfdi_test::RunSetup s = sfdi_test::default_setup();
  int runs = 2;
  std::uint64_t seed = 1000;
  double margin = sfdi_test::kTuningMargin;
  s.duration_s = 1800.0;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--runs")
      runs = std::stoi(value);
    else if (key == "--duration")
      s.duration_s = std::stod(value);
    else if (key == "--seed")
      seed = std::stoull(value);
    else if (key == "--margin")
      margin = std::stod(value);
    else if (key == "--uncertainty")
      s.observer.model_uncertainty = std::stod(value);
    else if (key == "--w20")
      s.turbulence_w20_mps = std::stod(value);
    else if (key == "--variant") {
      s.observer.variant = value == "kf" ? diagnosis::sfdi::ObserverVariant::kf
                                         : diagnosis::sfdi::ObserverVariant::kfi;
    } else {
      std::cerr << "sfdi_tune: unknown option " << key << "\n";
      return 2;
    }
  }
  std::vector<std::uint64_t> seeds;
  for (int r = 0; r < runs; ++r) seeds.push_back(seed + static_cast<std::uint64_t>(r));
  diagnosis::sfdi::WeightTuner all;
  const diagnosis::sfdi::SfdiWeights w = sfdi_test::tune(s, seeds, margin, &all);
  std::ostringstream comment;
  comment << "sfdi_tune: " << runs << " fault-free runs of " << s.duration_s << " s from seed "
          << seed << ", margin " << margin << ", model uncertainty " << s.observer.model_uncertainty
          << ", Dryden W20 " << s.turbulence_w20_mps << " m/s, " << all.samples()
          << " samples\nmax |r_bar_i|:";
  for (int i = 0; i < diagnosis::sfdi::kOutputs; ++i) comment << " " << all.max_abs()[i];
  diagnosis::sfdi::write_weights_file(out, w, comment.str());
  std::cout << comment.str() << "\nwrote " << out << "\n";
  return 0;
}
