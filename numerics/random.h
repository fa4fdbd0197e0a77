// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace fdisim::numerics {

/// A component's own random stream. std::mt19937_64's output sequence is fixed by the
/// standard; the normal variates come from our own Marsaglia polar transform (only log and
/// sqrt), because std::normal_distribution differs between standard libraries.
class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed);

  /// Uniform in [0, 1): the top 53 bits of one engine draw.
  double uniform();
  /// Standard normal variate N(0, 1).
  double normal();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// The fixed rule that gives each component its own stream: a SplitMix64 finalisation of the
/// scenario seed xor the FNV-1a hash of the component name. Documented in docs/ARCHITECTURE.md.
std::uint64_t derive_seed(std::uint64_t scenario_seed, std::string_view component_name);

}  // namespace fdisim::numerics
