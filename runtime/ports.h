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
#include "runtime/component_decl.h"
#include "runtime/digest.h"

namespace fdisim::runtime {

/// What the runtime knows of a topic once every component has declared its ports.
struct TopicBinding {
  std::string name;
  std::type_index type = typeid(void);
  std::unique_ptr<ChannelBase> channel;
  int producer = -1;         ///< component index, -1 until an output is declared
  int producer_divider = 1;  ///< the producer runs at steps k with k % divider == 0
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

  /// False for the handle of a port the component does not declare (Ports::output_if_declared).
  bool connected() const { return channel_ != nullptr; }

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

class Component;

/// Where a component takes the handles of the ports its declaration names (ComponentDecl):
/// a runtime binds every declared port before it calls Component::connect(), and connect()
/// can take only those, each once, with the declared type; the edge, need and use of an input
/// come from the declaration. Implemented by a runtime.
class Ports {
 public:
  virtual ~Ports() = default;

  /// The declared output of that topic. Throws std::logic_error when the declaration has none
  /// or declares another type.
  template <class T>
  Output<T> output(std::string_view topic) {
    return make_output<T>(take(Direction::output, topic, typeid(T), true));
  }
  /// The same, or an unconnected handle when the declaration has no such output (a port
  /// declared only when the scenario has what it carries).
  template <class T>
  Output<T> output_if_declared(std::string_view topic) {
    return make_output<T>(take(Direction::output, topic, typeid(T), false));
  }
  /// The declared input of that topic (throws as output()).
  template <class T>
  Input<T> input(std::string_view topic) {
    return make_input<T>(take(Direction::input, topic, typeid(T), true));
  }
  template <class T>
  Input<T> input_if_declared(std::string_view topic) {
    return make_input<T>(take(Direction::input, topic, typeid(T), false));
  }

 protected:
  /// Binds every port `component` declares (bind()), has it take their handles
  /// (Component::connect) and checks that it took every one. Throws std::logic_error naming a
  /// port it did not take.
  void connect(Component& component);

  /// The runtime's binding of one declared port of the component being connected.
  virtual TopicBinding& bind(const PortDecl& port) = 0;
  virtual StepDigest& current_digest() = 0;
  virtual std::uint64_t run_id() const = 0;

 private:
  struct Taken {
    TopicBinding* binding = nullptr;
    const PortDecl* port = nullptr;
  };
  Taken take(Direction direction, std::string_view topic, std::type_index type, bool required);

  template <class T>
  Output<T> make_output(const Taken& t) {
    if (t.binding == nullptr) return Output<T>();
    return Output<T>(static_cast<Channel<T>*>(t.binding->channel.get()), &current_digest(),
                     run_id());
  }
  template <class T>
  Input<T> make_input(const Taken& t) {
    if (t.binding == nullptr) return Input<T>();
    return Input<T>(t.binding, t.port->edge);
  }

  const ComponentDecl* connecting_ = nullptr;
  std::vector<TopicBinding*> bindings_;  // per declared port of the component being connected
  std::vector<bool> taken_;
};

}  // namespace fdisim::runtime
