// SPDX-License-Identifier: MIT
#include "app/cli/ctl_command.h"

#include <unistd.h>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <random>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "dds/type_support.h"

namespace fdisim::cli {

namespace fd = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

std::uint8_t action_code(const std::string& action) {
  if (action == "add") return ctl::COMMAND_ADD;
  if (action == "remove") return ctl::COMMAND_REMOVE;
  if (action == "activate") return ctl::COMMAND_ACTIVATE;
  if (action == "status") return ctl::COMMAND_STATUS;
  throw std::invalid_argument("unknown action '" + action + "' (add, remove, activate, status)");
}

class AckListener final : public fd::DataReaderListener {
 public:
  AckListener(std::uint64_t token, std::uint64_t request) : token_(token), request_(request) {}
  void on_data_available(fd::DataReader* reader) override {
    ctl::CommandAck a;
    fd::SampleInfo info;
    while (reader->take_next_sample(&a, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || a.token() != token_ || a.request_id() != request_) continue;
      std::lock_guard<std::mutex> lock(mutex);
      answer.accepted = a.accepted();
      answer.step = a.step();
      answer.granted_step = a.granted_step();
      answer.message = a.message().to_string();
      answered = true;
      cv.notify_all();
    }
  }
  std::mutex mutex;
  std::condition_variable cv;
  bool answered = false;
  CtlAnswer answer;

 private:
  std::uint64_t token_;
  std::uint64_t request_;
};

}  // namespace

CtlAnswer send_ctl(const CtlOptions& o) {
  const std::uint8_t action = action_code(o.action);
  if (action != ctl::COMMAND_STATUS && o.diagnoser.empty()) {
    throw std::invalid_argument("ctl " + o.action + ": name the diagnoser");
  }
  // A request id no other sender on the partition is likely to pick (the pid and a clock).
  const std::uint64_t request = (static_cast<std::uint64_t>(::getpid()) << 32) ^
                                static_cast<std::uint64_t>(Clock::now().time_since_epoch().count());
  fd::DomainParticipant* participant = dds::make_participant(o.run, "ctl");
  struct Cleanup {
    fd::DomainParticipant* p;
    ~Cleanup() { dds::delete_participant(p); }
  } cleanup{participant};
  fd::PublisherQos pq = fd::PUBLISHER_QOS_DEFAULT;
  pq.partition().push_back(dds::partition_of(o.run).c_str());
  fd::SubscriberQos sq = fd::SUBSCRIBER_QOS_DEFAULT;
  sq.partition().push_back(dds::partition_of(o.run).c_str());
  fd::Publisher* pub = participant->create_publisher(pq);
  fd::Subscriber* sub = participant->create_subscriber(sq);
  fd::TypeSupport command_type(new dds::TopicTypeSupport<ctl::Command>::PubSubType());
  fd::TypeSupport ack_type(new dds::TopicTypeSupport<ctl::CommandAck>::PubSubType());
  command_type.register_type(participant);
  ack_type.register_type(participant);
  fd::Topic* ct = participant->create_topic(dds::kCtlCommandTopic, command_type.get_type_name(),
                                            fd::TOPIC_QOS_DEFAULT);
  fd::Topic* at =
      participant->create_topic(dds::kCtlAckTopic, ack_type.get_type_name(), fd::TOPIC_QOS_DEFAULT);
  AckListener listener(o.run.token, request);
  fd::DataReader* reader = sub->create_datareader(at, dds::ctl_ack_reader_qos(), &listener);
  fd::DataWriter* writer = pub->create_datawriter(ct, dds::ctl_writer_qos());
  if (!pub || !sub || !ct || !at || !reader || !writer)
    throw std::runtime_error("DDS set-up failed");

  const auto deadline =
      Clock::now() + std::chrono::milliseconds(static_cast<long long>(o.timeout_s * 1000));
  // Both directions matched before the command goes (the topics are VOLATILE).
  for (;;) {
    fd::PublicationMatchedStatus pm;
    writer->get_publication_matched_status(pm);
    fd::SubscriptionMatchedStatus sm;
    reader->get_subscription_matched_status(sm);
    if (pm.current_count > 0 && sm.current_count > 0) break;
    if (Clock::now() > deadline) {
      throw std::runtime_error("no coordinator on domain " + std::to_string(o.run.domain) +
                               ", token " + std::to_string(o.run.token) + " within " +
                               std::to_string(o.timeout_s) +
                               " s (is the launch running? use the "
                               "domain and token it printed)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // discovery, not simulation time
  }
  ctl::Command c;
  c.run_id(o.run_id);
  c.token(o.run.token);
  c.request_id(request);
  c.action(action);
  c.diagnoser(o.diagnoser);
  if (!writer->write(&c)) throw std::runtime_error("command write failed");
  std::unique_lock<std::mutex> lock(listener.mutex);
  if (!listener.cv.wait_until(lock, deadline, [&] { return listener.answered; })) {
    throw std::runtime_error("the coordinator did not answer within " +
                             std::to_string(o.timeout_s) + " s");
  }
  return listener.answer;
}

CLI::App* add_ctl_command(CLI::App& app, CtlOptions& o) {
  CLI::App* ctl = app.add_subcommand(
      "ctl",
      "Add, remove or activate a diagnoser of a running launch (applied at the next step "
      "of that diagnoser beyond the coordinator's granted window, and recorded)");
  ctl->add_option("action", o.action, "add, remove, activate or status")
      ->required()
      ->check(CLI::IsMember({"add", "remove", "activate", "status"}));
  ctl->add_option("diagnoser", o.diagnoser, "A diagnoser of the run's scenario `diagnosers:`");
  ctl->add_option("--domain", o.run.domain, "DDS domain id of the run (as the launch printed it)")
      ->required()
      ->check(CLI::Range(0, dds::kMaxDomain));
  ctl->add_option("--token", o.run.token,
                  "Run token (partition) of the run; default: the domain id");
  ctl->add_option("--run-id", o.run_id,
                  "Only the run with this id (decimal; 0: any run on the token)");
  dds::add_transport_options(*ctl, o.transport);
  ctl->add_option("--timeout", o.timeout_s, "Seconds to find the coordinator and get its answer");
  ctl->parse_complete_callback([&o, ctl] {
    dds::apply_transport_options(o.transport, o.run);
    if (ctl->count("--token") == 0) o.run.token = static_cast<std::uint64_t>(o.run.domain);
  });
  return ctl;
}

int run_ctl_command(const CtlOptions& o) {
  try {
    const CtlAnswer a = send_ctl(o);
    if (a.accepted) {
      if (a.step >= 0) {
        std::printf("accepted: %s (granted through step %lld when it was decided)\n",
                    a.message.c_str(), static_cast<long long>(a.granted_step));
      } else {
        std::printf("%s\n", a.message.c_str());
      }
      return 0;
    }
    std::fprintf(stderr, "fdisim ctl: refused: %s\n", a.message.c_str());
    return 1;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fdisim ctl: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fdisim ctl: %s\n", e.what());
    return 3;
  }
}

}  // namespace fdisim::cli
