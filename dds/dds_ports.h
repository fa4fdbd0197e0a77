// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "dds/dds_channel.h"
#include "dds/participant.h"
#include "dds/wiring.h"
#include "runtime/membership.h"
#include "runtime/ports.h"

namespace fdisim::dds {

/// Ports of one component in its own process: every output is a DDS writer, every input a
/// DDS reader whose samples are gathered by step. The wiring says who produces what at which
/// divider (the producers run in other processes).
class DdsPorts final : public runtime::Ports {
 public:
  DdsPorts(eprosima::fastdds::dds::DomainParticipant* participant, const RunChannel& run,
           const Wiring& wiring, std::string self, std::uint64_t run_id, Inbox* inbox, int depth);

  /// Whether every writer and reader matched all its expected peers; else names one missing.
  bool all_matched(std::string* missing) const;
  /// With a membership, an input whose producer is absent at the required step is not waited
  /// for (the producer computes nothing there; the component sees nullptr, as in one process).
  void set_membership(const runtime::Membership* membership) { membership_ = membership; }
  /// Moves handed-over samples into the stores (caller holds the inbox mutex).
  void absorb();
  /// Whether every input of step k is present (after absorb()); else names the first missing.
  /// `missing_channel` (optional) receives the first missing input's channel (for Inbox::wanted)
  /// and `missing_step` its step.
  bool inputs_ready(std::int64_t k, std::string* missing, const void** missing_channel = nullptr,
                    std::int64_t* missing_step = nullptr) const;
  /// After step k: drops samples no later step needs.
  void prune(std::int64_t k);
  /// Waits until every sample written was acknowledged by every matched reader.
  void wait_for_acknowledgments(double timeout_s);

  runtime::StepDigest& digest() { return digest_; }

 protected:
  runtime::TopicBinding& bind(std::string_view topic, std::type_index type,
                              ChannelMaker make) override;
  void declare_output(runtime::TopicBinding& binding) override;
  void declare_input(runtime::TopicBinding& binding, runtime::Edge edge, runtime::Need need,
                     runtime::Use use) override;
  runtime::StepDigest& current_digest() override { return digest_; }
  std::uint64_t run_id() const override { return run_id_; }

 private:
  struct TopicState {
    runtime::TopicBinding binding;
    DdsChannelBase* channel = nullptr;
    eprosima::fastdds::dds::Topic* topic = nullptr;
    eprosima::fastdds::dds::DataWriter* writer = nullptr;
    eprosima::fastdds::dds::DataReader* reader = nullptr;
    int expected_readers = 0;
  };
  struct InputPort {
    TopicState* state;
    runtime::Edge edge;
    std::string producer;
    runtime::Use use = runtime::Use::always;
  };
  const runtime::Membership* membership_ = nullptr;

  eprosima::fastdds::dds::DomainParticipant* participant_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  RunChannel run_;
  const Wiring& wiring_;
  std::string self_;
  std::uint64_t run_id_;
  Inbox* inbox_;
  int depth_;
  runtime::StepDigest digest_;
  std::map<std::string, std::unique_ptr<TopicState>, std::less<>> topics_;
  std::vector<InputPort> inputs_;
};

}  // namespace fdisim::dds
