// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "runtime/channel.h"
#include "runtime/digest.h"

namespace fdisim::runtime {

/// How an input relates to its producer's step (ARCHITECTURE.md, "Time and determinism").
enum class Edge {
  same_step,      ///< input of step k is the producer's output of step k (or its latest before)
  previous_step,  ///< the producer's latest output strictly before step k: cuts a feedback loop
};

/// Whether a missing producer is an error.
enum class Need { required, optional };

/// When a component reads an input. `while_active`: the producer is a diagnoser and the
/// component uses its sample only when that diagnoser is the active one at the sample's step
/// (runtime::Membership::active_at); a multi-process runtime then never waits for a shadow's
/// sample, so a shadow is not on the consumer's critical path. Such an input may be absent at
/// a step where its producer was a shadow even though the producer computed it: the component
/// must ignore a sample whose producer was not active at the sample's step (it would see it
/// in one process and maybe not in another).
enum class Use { always, while_active };

/// What the runtime knows of a topic once every component has declared its ports.
struct TopicBinding {
  std::string name;
  std::type_index type = typeid(void);
  std::unique_ptr<ChannelBase> channel;
  int producer = -1;          ///< component index, -1 until an output is declared
  int producer_divider = 1;   ///< the producer runs at steps k with k % divider == 0
};

/// The step the input of step `k` must come from: the producer's latest step <= k - lag,
/// lag = 0 for same_step and 1 for previous_step; -1 when there is none (before its first step).
inline std::int64_t required_step(std::int64_t k, Edge edge, int producer_divider) {
  const std::int64_t last = k - (edge == Edge::previous_step ? 1 : 0);
  if (last < 0) return -1;
  return last - last % producer_divider;
}

/// Collects a component's step digest: every sample it publishes is folded in.
class StepDigest {
 public:
  void fold(std::uint64_t sample_digest) {
    d_.add(sample_digest);
    published_ = true;
  }
  bool published() const { return published_; }
  std::uint64_t take() {
    const std::uint64_t v = d_.value();
    d_ = Digest{};
    published_ = false;
    return v;
  }

 private:
  Digest d_;
  bool published_ = false;
};

/// A component's handle to publish one topic.
template <class T>
class Output {
 public:
  Output() = default;
  Output(Channel<T>* channel, StepDigest* digest, std::uint64_t run_id)
      : channel_(channel), digest_(digest), run_id_(run_id) {}

  /// Stamps the header (run id, step), publishes, and folds the sample into the step digest.
  void publish(std::int64_t k, T& sample) {
    sample.header().run_id(run_id_);
    sample.header().step(static_cast<std::uint64_t>(k));
    channel_->publish(k, sample);
    digest_->fold(sample_digest(sample));
  }

 private:
  Channel<T>* channel_ = nullptr;
  StepDigest* digest_ = nullptr;
  std::uint64_t run_id_ = 0;
};

/// A component's handle to read one topic, by step.
template <class T>
class Input {
 public:
  Input() = default;
  Input(const TopicBinding* binding, Edge edge) : binding_(binding), edge_(edge) {}

  bool connected() const { return binding_ != nullptr && binding_->producer >= 0; }

  /// The sample this input sees at step k, or nullptr when the producer has none yet (or the
  /// topic has no producer and the input is optional).
  const T* at(std::int64_t k) const {
    if (!connected()) return nullptr;
    const std::int64_t s = required_step(k, edge_, binding_->producer_divider);
    if (s < 0) return nullptr;
    return static_cast<const Channel<T>*>(binding_->channel.get())->find(s);
  }

 private:
  const TopicBinding* binding_ = nullptr;
  Edge edge_ = Edge::same_step;
};

/// Where components declare what they consume and produce; implemented by a runtime.
class Ports {
 public:
  virtual ~Ports() = default;

  template <class T>
  Output<T> output(std::string_view topic) {
    TopicBinding& b = bind(topic, typeid(T), &make_ring<T>);
    declare_output(b);
    return Output<T>(static_cast<Channel<T>*>(b.channel.get()), &current_digest(), run_id());
  }

  template <class T>
  Input<T> input(std::string_view topic, Edge edge, Need need = Need::required,
                 Use use = Use::always) {
    TopicBinding& b = bind(topic, typeid(T), &make_ring<T>);
    declare_input(b, edge, need, use);
    return Input<T>(&b, edge);
  }

 protected:
  template <class T>
  static std::unique_ptr<ChannelBase> make_ring() {
    return std::make_unique<RingChannel<T>>();
  }
  using ChannelMaker = std::unique_ptr<ChannelBase> (*)();
  virtual TopicBinding& bind(std::string_view topic, std::type_index type, ChannelMaker make) = 0;
  virtual void declare_output(TopicBinding& binding) = 0;
  virtual void declare_input(TopicBinding& binding, Edge edge, Need need, Use use) = 0;
  virtual StepDigest& current_digest() = 0;
  virtual std::uint64_t run_id() const = 0;
};

}  // namespace fdisim::runtime
