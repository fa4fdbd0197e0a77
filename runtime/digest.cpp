// SPDX-License-Identifier: MIT
#include "runtime/digest.h"

namespace fdisim::runtime {

void Digest::add_bytes(const char* data, std::size_t size) {
  std::size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, data + i, 8);
    add(word);
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, data + i, size - i);
  add(tail);
  add(size);  // so that trailing zero bytes still change the digest
}

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001B3ull;
  }
  return h;
}

}  // namespace fdisim::runtime
