// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

#include "runtime/digest.h"

namespace fdisim::runtime {

/// The run fingerprint: for every step k in ascending order, and within a step for every
/// component that published at k in ascending order of its name, fold (k, FNV-1a(name),
/// step digest). Equal fingerprints mean identical runs. Every runtime (one process or many)
/// folds in this same order, so the modes can be compared.
class RunFingerprint {
 public:
  void fold(std::int64_t k, std::uint64_t name_hash, std::uint64_t step_digest) {
    d_.add(static_cast<std::uint64_t>(k));
    d_.add(name_hash);
    d_.add(step_digest);
  }
  std::uint64_t value() const { return d_.value(); }
  /// 16 lower-case hex digits.
  std::string hex() const;

 private:
  Digest d_;
};

std::string to_hex(std::uint64_t value);

}  // namespace fdisim::runtime
