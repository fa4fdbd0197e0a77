// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

namespace fdisim::runtime {

class ChannelBase {
 public:
  virtual ~ChannelBase() = default;
};

/// One topic's samples, looked up by step, never by arrival order. The in-process bus keeps a
/// short ring; the DDS transport (multi-process runtime) keeps a cache fed by its reader.
template <class T>
class Channel : public ChannelBase {
 public:
  virtual void publish(std::int64_t step, const T& sample) = 0;
  /// The sample of exactly this step, or nullptr if it is not there.
  virtual const T* find(std::int64_t step) const = 0;
};

/// In-process channel: the last kDepth samples. Within one process the schedule runs every
/// producer before its same-step consumers, and a consumer needs at most the sample one
/// producer period back, so a small ring is enough (find() checks the step, never guesses).
template <class T>
class RingChannel final : public Channel<T> {
 public:
  static constexpr int kDepth = 4;

  void publish(std::int64_t step, const T& sample) override {
    Slot& slot = slots_[static_cast<std::size_t>(next_)];
    slot.step = step;
    slot.sample = sample;
    next_ = (next_ + 1) % kDepth;
  }

  const T* find(std::int64_t step) const override {
    for (const Slot& slot : slots_) {
      if (slot.step == step) return &slot.sample;
    }
    return nullptr;
  }

 private:
  struct Slot {
    std::int64_t step = -1;
    T sample{};
  };
  std::array<Slot, kDepth> slots_{};
  int next_ = 0;
};

}  // namespace fdisim::runtime
