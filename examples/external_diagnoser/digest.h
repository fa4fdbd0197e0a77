// SPDX-License-Identifier: MIT
// fdisim-digest-v1 as docs/PROTOCOL.md ("Step digests") defines it, written from that text:
// the CDR bytes of a sample (plain CDR, little endian, no encapsulation header, padding
// zero) hashed 8 bytes at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

namespace external {

class Digest {
 public:
  void add(std::uint64_t word) {
    h_ ^= word;
    h_ *= 0x9E3779B97F4A7C15ull;
    h_ ^= h_ >> 29;
  }
  void add_bytes(const char* data, std::size_t size) {
    std::size_t i = 0;
    for (; i + 8 <= size; i += 8) {
      std::uint64_t word;
      std::memcpy(&word, data + i, 8);  // little-endian host: the word's bytes in order
      add(word);
    }
    std::uint64_t tail = 0;
    std::memcpy(&tail, data + i, size - i);
    add(tail);
    add(size);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ull;
};

/// The digest of one sample of a generated type.
template <class T>
std::uint64_t sample_digest(const T& sample) {
  char buffer[2048] = {};  // zeroed: padding bytes are hashed as 0
  eprosima::fastcdr::FastBuffer fast_buffer(buffer, sizeof buffer);
  eprosima::fastcdr::Cdr cdr(fast_buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  sample.serialize(cdr);
  Digest d;
  d.add_bytes(buffer, cdr.getSerializedDataLength());
  return d.value();
}

/// A member's step digest: the digests of every sample it published at that step, in order.
inline std::uint64_t step_digest(std::uint64_t only_sample_digest) {
  Digest d;
  d.add(only_sample_digest);
  return d.value();
}

}  // namespace external
