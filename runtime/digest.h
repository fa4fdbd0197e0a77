// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

namespace fdisim::runtime {

/// fdisim-digest-v1: a 64-bit running hash over 64-bit words. Not cryptographic; it only has
/// to make accidental equality of different runs vanishingly unlikely and be cheap per step.
class Digest {
 public:
  void add(std::uint64_t word) {
    h_ ^= word;
    h_ *= 0x9E3779B97F4A7C15ull;
    h_ ^= h_ >> 29;
  }
  void add_bytes(const char* data, std::size_t size);
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ull;
};

/// FNV-1a 64 of a string: stable name hashes (component names in the fingerprint).
std::uint64_t fnv1a64(std::string_view text);

/// The digest of one sample: its CDR serialisation (the bytes DDS would carry), hashed.
/// Covers every field of a generated type without per-type code.
template <class T>
std::uint64_t sample_digest(const T& sample) {
  constexpr std::size_t kCapacity = 2048;
  static_assert(sizeof(T) < kCapacity / 2, "sample type too large for the digest buffer");
  // Zeroed: CDR alignment skips padding bytes without writing them, and the digest must not
  // hash whatever the stack held there (it differed between processes).
  char buffer[kCapacity] = {};
  eprosima::fastcdr::FastBuffer fast_buffer(buffer, kCapacity);
  eprosima::fastcdr::Cdr cdr(fast_buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  sample.serialize(cdr);
  Digest d;
  d.add_bytes(buffer, cdr.getSerializedDataLength());
  return d.value();
}

}  // namespace fdisim::runtime
