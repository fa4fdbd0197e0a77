// SPDX-License-Identifier: MIT
#include "dds/dds_ports.h"

#include <stdexcept>

#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "dds/type_support.h"
#include "runtime/dataflow.h"

namespace fdisim::dds {

namespace fd = eprosima::fastdds::dds;

namespace {

/// Makes the channel of a type: owned as a runtime::ChannelBase (through Channel<T>), driven
/// through its DdsChannelBase side.
using ChannelFactory = std::unique_ptr<runtime::ChannelBase> (*)(Inbox*, std::uint64_t,
                                                                 DdsChannelBase**);

template <class T>
std::unique_ptr<runtime::ChannelBase> make_channel(Inbox* inbox, std::uint64_t run_id,
                                                   DdsChannelBase** dds_side) {
  auto channel =
      std::make_unique<DdsChannel<T, typename TopicTypeSupport<T>::PubSubType>>(inbox, run_id);
  *dds_side = channel.get();
  std::unique_ptr<runtime::Channel<T>> typed = std::move(channel);
  return typed;
}

template <class... Ts>
ChannelFactory factory_for(std::type_index type, TypeList<Ts...>) {
  ChannelFactory found = nullptr;
  ((type == std::type_index(typeid(Ts)) ? (found = &make_channel<Ts>, 0) : 0), ...);
  return found;
}

}  // namespace

DdsPorts::DdsPorts(fd::DomainParticipant* participant, const RunChannel& run, const Wiring& wiring,
                   std::string self, std::uint64_t run_id, Inbox* inbox, int depth)
    : participant_(participant),
      run_(run),
      wiring_(wiring),
      self_(std::move(self)),
      run_id_(run_id),
      inbox_(inbox),
      depth_(depth) {
  fd::PublisherQos pub_qos = fd::PUBLISHER_QOS_DEFAULT;
  pub_qos.partition().push_back(partition_of(run_).c_str());
  publisher_ = participant_->create_publisher(pub_qos);
  fd::SubscriberQos sub_qos = fd::SUBSCRIBER_QOS_DEFAULT;
  sub_qos.partition().push_back(partition_of(run_).c_str());
  subscriber_ = participant_->create_subscriber(sub_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw std::runtime_error("cannot create the DDS publisher/subscriber");
  }
}

DdsPorts::TopicState& DdsPorts::topic_state(const std::string& topic, std::type_index type) {
  auto it = topics_.find(topic);
  if (it != topics_.end()) return *it->second;
  const ChannelFactory factory = factory_for(type, TopicTypes{});
  if (factory == nullptr) {
    throw runtime::WiringError("topic '" + topic + "': type " + runtime::type_name(type) +
                               " has no TopicTypeSupport (add it in dds/type_support.h)");
  }
  auto state = std::make_unique<TopicState>();
  state->binding.name = topic;
  state->binding.type = type;
  state->binding.channel = factory(inbox_, run_id_, &state->channel);
  if (const auto* info = wiring_.topic(topic); info && !info->producer.empty()) {
    state->binding.producer = 0;  // "connected": the producer runs somewhere in this run
    state->binding.producer_divider = info->producer_divider;
  }
  fd::TypeSupport support(state->channel->make_type());
  support.register_type(participant_);
  state->topic =
      participant_->create_topic(wire_topic(topic), support.get_type_name(), fd::TOPIC_QOS_DEFAULT);
  if (state->topic == nullptr) {
    throw std::runtime_error("cannot create DDS topic '" + wire_topic(topic) + "'");
  }
  return *topics_.emplace(topic, std::move(state)).first->second;
}

runtime::TopicBinding& DdsPorts::bind(const runtime::PortDecl& port) {
  TopicState& state = topic_state(port.topic, port.type);
  const auto* info = wiring_.topic(port.topic);
  if (port.direction == runtime::Direction::output) {
    state.writer = publisher_->create_datawriter(state.topic, data_writer_qos(depth_));
    if (state.writer == nullptr) throw std::runtime_error("cannot create writer " + port.topic);
    state.channel->set_writer(state.writer);
    if (info) {
      for (const auto& consumer : info->consumers) {
        if (consumer == self_) {
          state.channel->keep_own_samples();
        } else {
          ++state.expected_readers;
        }
      }
    }
    return state.binding;
  }
  const bool remote = info && !info->producer.empty() && info->producer != self_;
  if (remote && state.reader == nullptr) {
    state.reader = subscriber_->create_datareader(state.topic, data_reader_qos(depth_),
                                                  state.channel->listener());
    if (state.reader == nullptr) throw std::runtime_error("cannot create reader " + port.topic);
  }
  inputs_.push_back(InputPort{&state, port.edge, info ? info->producer : std::string(), port.use});
  return state.binding;
}

bool DdsPorts::all_matched(std::string* missing) const {
  for (const auto& [name, state] : topics_) {
    if (state->writer != nullptr) {
      fd::PublicationMatchedStatus status;
      state->writer->get_publication_matched_status(status);
      if (status.current_count < state->expected_readers) {
        if (missing) {
          *missing = "writer '" + name + "' matched " + std::to_string(status.current_count) +
                     " of " + std::to_string(state->expected_readers) + " readers";
        }
        return false;
      }
    }
    if (state->reader != nullptr) {
      fd::SubscriptionMatchedStatus status;
      state->reader->get_subscription_matched_status(status);
      if (status.current_count < 1) {
        if (missing) *missing = "reader '" + name + "' has no writer yet";
        return false;
      }
    }
  }
  return true;
}

void DdsPorts::absorb() {
  for (auto& [name, state] : topics_) {
    if (state->reader != nullptr) state->channel->absorb();
  }
}

bool DdsPorts::inputs_ready(std::int64_t k, std::string* missing, const void** missing_channel,
                            std::int64_t* missing_step) const {
  for (const InputPort& in : inputs_) {
    const runtime::TopicBinding& b = in.state->binding;
    if (b.producer < 0 || in.state->reader == nullptr) continue;
    const std::int64_t s = runtime::required_step(k, in.edge, b.producer_divider);
    if (s >= 0 && membership_ && !membership_->present(in.producer, s)) continue;
    // A shadow's sample is never used (runtime::Use::while_active): do not wait for it.
    if (s >= 0 && membership_ && in.use == runtime::Use::while_active &&
        membership_->active_at(s) != in.producer) {
      continue;
    }
    if (s >= 0 && !in.state->channel->has(s)) {
      if (missing) *missing = b.name + " of step " + std::to_string(s);
      if (missing_channel) *missing_channel = static_cast<const DdsChannelBase*>(in.state->channel);
      if (missing_step) *missing_step = s;
      return false;
    }
  }
  return true;
}

void DdsPorts::prune(std::int64_t k) {
  std::map<TopicState*, std::int64_t> keep_from;
  for (const InputPort& in : inputs_) {
    const std::int64_t s = runtime::required_step(k, in.edge, in.state->binding.producer_divider);
    auto [it, inserted] = keep_from.emplace(in.state, s);
    if (!inserted && s < it->second) it->second = s;
  }
  for (auto& [state, s] : keep_from) {
    if (s > 0) state->channel->prune_below(s);
  }
}

void DdsPorts::wait_for_acknowledgments(double timeout_s) {
  const auto secs = static_cast<std::int32_t>(timeout_s);
  const auto nanos = static_cast<std::uint32_t>((timeout_s - secs) * 1e9);
  for (auto& [name, state] : topics_) {
    if (state->writer != nullptr) {
      state->writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(secs, nanos));
    }
  }
}

}  // namespace fdisim::dds
