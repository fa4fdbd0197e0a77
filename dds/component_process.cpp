// SPDX-License-Identifier: MIT
#include "dds/component_process.h"

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <optional>

#include <CLI/CLI.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "components/assembly.h"
#include "components/block_params.h"
#include "config/config_error.h"
#include "config/diagnoser_changes.h"
#include "config/diagnosers/external_kind.h"
#include "config/scenario_diff.h"
#include "dds/control.h"
#include "dds/dds_ports.h"
#include "dds/scenario_check.h"
#include "dds/transport_options.h"
#include "dds/type_support.h"
#include "dds/wiring.h"
#include "fdisim_run_controlPubSubTypes.h"

namespace fdisim::dds {

namespace fd = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

constexpr auto kKeepAlive = std::chrono::milliseconds(100);

/// The grant as the stepping thread sees it (guarded by the inbox mutex).
struct GrantState {
  bool seen = false;
  std::int64_t up_to = -1;
  std::uint8_t state = ctl::GRANT_RUN;
  std::string reason;
  std::vector<runtime::MembershipChange> changes;  ///< the live changes granted so far
  /// When the last grant of this run arrived: the coordinator repeats its latest grant while
  /// it runs (issue 24, a watched coordinator), so silence means it stopped, died or is cut off.
  std::optional<std::chrono::steady_clock::time_point> last_grant_at;
  /// The run id of a grant of our token that is not ours: the coordinator resolved another
  /// scenario. With its text (rt/fdisim/scenario) the member names the first differing key.
  std::optional<std::uint64_t> foreign_run_id;
  std::optional<std::string> run_text;
};

class GrantListener final : public fd::DataReaderListener {
 public:
  GrantListener(Inbox* inbox, GrantState* grant, std::uint64_t run_id, std::uint64_t token)
      : inbox_(inbox), grant_(grant), run_id_(run_id), token_(token) {}
  void on_data_available(fd::DataReader* reader) override {
    ctl::Grant g;
    fd::SampleInfo info;
    bool any = false;
    while (reader->take_next_sample(&g, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || g.token() != token_) continue;
      std::lock_guard<std::mutex> lock(inbox_->mutex);
      if (g.protocol() != ctl::PROTOCOL_VERSION) {
        grant_->state = ctl::GRANT_ABORT;
        grant_->reason = "the coordinator speaks fdisim protocol " + std::to_string(g.protocol()) +
                         ", this member " + std::to_string(ctl::PROTOCOL_VERSION);
        any = true;
        continue;
      }
      if (g.run_id() != run_id_) {
        // Another resolved scenario than the coordinator's: only its refusal is for us.
        grant_->foreign_run_id = g.run_id();
        if (g.state() != ctl::GRANT_RUN) {
          grant_->state = g.state();
          grant_->reason = g.reason().to_string();
          any = true;
        }
        continue;
      }
      grant_->last_grant_at = std::chrono::steady_clock::now();
      // The coordinator's announcement (RUN, up_to_step -1, before admission) is not a grant.
      if (g.up_to_step() >= 0 || g.state() != ctl::GRANT_RUN) grant_->seen = true;
      if (g.up_to_step() > grant_->up_to) grant_->up_to = g.up_to_step();
      if (g.changes().size() > grant_->changes.size()) grant_->changes = dds::from_msg(g.changes());
      if (g.state() != ctl::GRANT_RUN) {
        grant_->state = g.state();
        grant_->reason = g.reason().to_string();
      }
      any = true;
    }
    if (any) inbox_->cv.notify_all();
  }

 private:
  Inbox* inbox_;
  GrantState* grant_;
  std::uint64_t run_id_;
  std::uint64_t token_;
};

/// The coordinator's resolved scenario (rt/fdisim/scenario), kept for a foreign run id.
class ScenarioListener final : public fd::DataReaderListener {
 public:
  ScenarioListener(Inbox* inbox, GrantState* grant, std::uint64_t token)
      : inbox_(inbox), grant_(grant), token_(token) {}
  void on_data_available(fd::DataReader* reader) override {
    ctl::ResolvedScenario text;
    fd::SampleInfo info;
    while (reader->take_next_sample(&text, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || text.token() != token_) continue;
      std::lock_guard<std::mutex> lock(inbox_->mutex);
      grant_->run_text = text.text();
      inbox_->cv.notify_all();
    }
  }

 private:
  Inbox* inbox_;
  GrantState* grant_;
  std::uint64_t token_;
};

/// Everything the member process owns on the bus.
class Member {
 public:
  Member(const std::string& name, const ComponentOptions& o, const config::Scenario& s)
      : name_(name), options_(o), scenario_(s), run_id_(setup::run_id_for(s)) {}

  ~Member() { delete_participant(participant_); }

  int run() {
    // The dataflow from the declarations; of the members only this one is built.
    const Wiring wiring = wiring_of(scenario_);
    const runtime::ComponentDecl& own = wiring.declaration(name_);
    membership_ = config::membership_of(scenario_);
    assembly::BuildContext context;
    context.trim = setup::trim_for(scenario_);
    context.record_dir = own.writes_files ? options_.record_dir : "";
    context.membership = &membership_;
    component_ = assembly::make_component(scenario_, context, name_);
    participant_ = make_participant(options_.run, name_);
    open_control();
    ports_ = std::make_unique<DdsPorts>(participant_, options_.run, wiring, name_, run_id_, &inbox_,
                                        options_.depth);
    ports_->set_membership(&membership_);
    ports_->connect(*component_);

    if (!handshake()) return result_;
    return step_loop();
  }

 private:
  void open_control() {
    fd::PublisherQos pq = fd::PUBLISHER_QOS_DEFAULT;
    pq.partition().push_back(partition_of(options_.run).c_str());
    fd::SubscriberQos sq = fd::SUBSCRIBER_QOS_DEFAULT;
    sq.partition().push_back(partition_of(options_.run).c_str());
    fd::Publisher* pub = participant_->create_publisher(pq);
    fd::Subscriber* sub = participant_->create_subscriber(sq);
    fd::TypeSupport report_type(new CheckedPubSubType<ctl::ReportPubSubType>());
    fd::TypeSupport grant_type(new CheckedPubSubType<ctl::GrantPubSubType>());
    report_type.register_type(participant_);
    grant_type.register_type(participant_);
    fd::Topic* report_topic = participant_->create_topic(kReportTopic, report_type.get_type_name(),
                                                         fd::TOPIC_QOS_DEFAULT);
    fd::Topic* grant_topic =
        participant_->create_topic(kGrantTopic, grant_type.get_type_name(), fd::TOPIC_QOS_DEFAULT);
    if (!pub || !sub || !report_topic || !grant_topic)
      throw std::runtime_error("DDS set-up failed");
    report_writer_ = pub->create_datawriter(report_topic, report_writer_qos());
    grant_listener_ =
        std::make_unique<GrantListener>(&inbox_, &grant_, run_id_, options_.run.token);
    grant_reader_ = sub->create_datareader(grant_topic, grant_reader_qos(), grant_listener_.get());
    if (!report_writer_ || !grant_reader_) throw std::runtime_error("DDS control endpoints failed");
    fd::TypeSupport scenario_type(new CheckedPubSubType<ctl::ResolvedScenarioPubSubType>());
    scenario_type.register_type(participant_);
    fd::Topic* scenario_topic = participant_->create_topic(
        kScenarioTopic, scenario_type.get_type_name(), fd::TOPIC_QOS_DEFAULT);
    scenario_listener_ = std::make_unique<ScenarioListener>(&inbox_, &grant_, options_.run.token);
    if (!scenario_topic ||
        !sub->create_datareader(scenario_topic, grant_reader_qos(), scenario_listener_.get())) {
      throw std::runtime_error("DDS scenario reader failed");
    }
    report_.run_id(run_id_);
    report_.token(options_.run.token);
    report_.member(name_);
    report_.pid(static_cast<long long>(::getpid()));
    report_.host(host_name());
    report_.host_id(host_id());
    report_.protocol(ctl::PROTOCOL_VERSION);
  }

  bool control_matched(std::string* missing) const {
    fd::PublicationMatchedStatus pub;
    report_writer_->get_publication_matched_status(pub);
    fd::SubscriptionMatchedStatus sub;
    grant_reader_->get_subscription_matched_status(sub);
    if (pub.current_count < 1 || sub.current_count < 1) {
      *missing = "the coordinator";
      return false;
    }
    return true;
  }

  void send(std::uint8_t kind, const std::string& detail = "") {
    report_.kind(kind);
    report_.completed_step(completed_);
    report_.steps() = batch_;
    report_.detail(detail.substr(0, 250));
    batch_.clear();
    if (!report_writer_->write(&report_)) throw std::runtime_error("report write failed");
  }

  // Start-up: every writer and reader matched all expected peers, then READY until granted
  // (repeated: the first sample after a match can be lost).
  //
  // The matched statuses are read WITHOUT the inbox mutex: Fast DDS holds a reader's own mutex
  // while it runs that reader's listener, and our listeners take the inbox mutex, so asking a
  // reader for its status under the inbox mutex can deadlock the whole participant (seen: one
  // member in 20-40 start-ups hung, its receive threads blocked, so its peers never matched it).
  bool handshake() {
    const auto deadline =
        Clock::now() +
        std::chrono::milliseconds(static_cast<long long>(options_.join_timeout_s * 1000));
    auto announced = Clock::now() - std::chrono::seconds(1);
    for (;;) {
      std::string missing, control_missing;
      const bool control_ok = control_matched(&control_missing);
      const bool ports_ok = ports_->all_matched(&missing);
      if (const auto text = foreign_run_text(); text && control_ok) {
        return refuse_foreign_scenario(*text);
      }
      if (ports_ok && control_ok) break;
      if (ports_ok) missing = control_missing;
      bool ended = false;
      std::string reason;
      {
        std::lock_guard<std::mutex> lock(inbox_.mutex);
        ended = grant_.state != ctl::GRANT_RUN;
        reason = grant_.reason;
      }
      if (stop_requested()) return interrupted();
      if (ended) return ended_early(reason);
      if (control_ok && Clock::now() - announced > std::chrono::milliseconds(200)) {
        // Present but not ready: tell the coordinator what is missing (its join message).
        announced = Clock::now();
        send(ctl::REPORT_WAITING, "matching: " + missing);
      }
      if (Clock::now() > deadline) {
        std::fprintf(stderr, "%s: gave up after %.0f s waiting for %s\n", name_.c_str(),
                     options_.join_timeout_s, missing.c_str());
        result_ = kComponentFailed;
        return false;
      }
      std::unique_lock<std::mutex> lock(inbox_.mutex);
      inbox_.cv.wait_for(lock, std::chrono::milliseconds(10));
    }
    std::unique_lock<std::mutex> lock(inbox_.mutex);
    while (!grant_.seen) {
      lock.unlock();
      if (const auto text = foreign_run_text()) return refuse_foreign_scenario(*text);
      send(ctl::REPORT_READY);
      lock.lock();
      inbox_.cv.wait_for(lock, std::chrono::milliseconds(200), [&] { return grant_.seen; });
      if (stop_requested()) return interrupted();
      if (grant_.state != ctl::GRANT_RUN) return ended_early(grant_.reason);
      if (Clock::now() > deadline) {
        std::fprintf(stderr, "%s: no grant from the coordinator within %.0f s\n", name_.c_str(),
                     options_.join_timeout_s);
        result_ = kComponentFailed;
        return false;
      }
    }
    return true;
  }

  /// The coordinator's resolved scenario once a grant showed that its run id is not ours.
  std::optional<std::string> foreign_run_text() {
    std::lock_guard<std::mutex> lock(inbox_.mutex);
    if (!grant_.foreign_run_id) return std::nullopt;
    return grant_.run_text;
  }

  // The coordinator's run id is not ours: say at which key our resolved scenario differs (its
  // refusal names us, docs/PROTOCOL.md section 4.1), then wait briefly for that refusal.
  bool refuse_foreign_scenario(const std::string& run_text) {
    std::string where = config::first_difference(run_id_text(scenario_), run_text);
    if (where.empty()) where = "the same keys, another text (another fdisim version?)";
    const std::string detail = "first differing key " + where;
    std::fprintf(stderr, "%s: this member's resolved scenario differs from the run's: %s\n",
                 name_.c_str(), detail.c_str());
    send(ctl::REPORT_FAILED, detail);
    report_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
    result_ = kComponentFailed;
    component_->finish();
    return false;
  }

  bool ended_early(const std::string& reason) {
    std::fprintf(stderr, "%s: the run ended before it started: %s\n", name_.c_str(),
                 reason.c_str());
    result_ = kComponentFailed;
    component_->finish();
    return false;
  }

  bool interrupted() {
    result_ = kComponentInterrupted;
    component_->finish();
    return false;
  }

  int step_loop() {
    const int d = component_->rate_divider();
    const std::int64_t last = scenario_.steps();
    std::int64_t granted = -1;
    bool here = true;
    bool stepped = false;
    for (std::int64_t k = 0; k <= last; k += d) {
      {
        std::unique_lock<std::mutex> lock(inbox_.mutex);
        for (;;) {
          ports_->absorb();
          granted = grant_.up_to;
          if (grant_.state != ctl::GRANT_RUN || stop_requested()) break;
          // The live changes come with the grant that first covers their step: in force
          // before anything at or beyond it is computed (the stepping thread owns membership_).
          apply_live_changes();
          std::string missing;
          const bool grant_ok = granted >= k;
          const void* channel = nullptr;
          std::int64_t step = 0;
          here = membership_.present(name_, k);
          if (grant_ok && (!here || ports_->inputs_ready(k, &missing, &channel, &step))) break;
          inbox_.wanted = grant_ok ? channel : Inbox::kGrantOnly;
          inbox_.wanted_step = step;
          const auto woke = inbox_.cv.wait_for(lock, kKeepAlive);
          inbox_.wanted = nullptr;
          if (coordinator_lost_too_long()) {
            lock.unlock();
            return coordinator_lost(k);
          }
          if (woke == std::cv_status::timeout) {
            const std::string what = grant_ok ? missing : "grant of step " + std::to_string(k);
            lock.unlock();
            send(batch_.empty() ? ctl::REPORT_WAITING : ctl::REPORT_PROGRESS,
                 "waiting for " + what);
            lock.lock();
          }
        }
        if (grant_.state != ctl::GRANT_RUN) return leave(grant_.state, grant_.reason);
        if (stop_requested()) {
          lock.unlock();
          return leave(ctl::GRANT_ABORT, "signal " + std::to_string(stop_signal()));
        }
      }
      try {
        if (here) {
          // Absent: nothing computed, nothing published; the step still completes.
          if (stepped && membership_.joins_at(name_, k)) component_->rejoin(k);
          component_->step(k);
          stepped = true;
        }
      } catch (const std::exception& e) {
        send(ctl::REPORT_FAILED, "step " + std::to_string(k) + ": " + e.what());
        std::fprintf(stderr, "%s: step %lld failed: %s\n", name_.c_str(), static_cast<long long>(k),
                     e.what());
        component_->finish();
        return kComponentFailed;
      }
      ports_->prune(k);
      runtime::StepDigest& digest = ports_->digest();
      if (digest.published()) {
        ctl::StepEntry e;
        e.step(k);
        e.digest(digest.take());
        batch_.push_back(e);
      }
      completed_ = std::min<std::int64_t>(k + d - 1, last);
      if (static_cast<int>(batch_.size()) >= options_.report_every || completed_ == last ||
          k + d > granted) {
        send(ctl::REPORT_PROGRESS);
      }
    }
    component_->finish();
    send(ctl::REPORT_FINISHED);
    ports_->wait_for_acknowledgments(5.0);
    report_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
    // Stay until the coordinator ends the run, so that it never sees a finished member vanish.
    std::unique_lock<std::mutex> lock(inbox_.mutex);
    inbox_.cv.wait_for(lock, std::chrono::seconds(5),
                       [&] { return grant_.state != ctl::GRANT_RUN || stop_requested(); });
    return kComponentOk;
  }

  // Guarded by the inbox mutex.
  bool coordinator_lost_too_long() const {
    return grant_.last_grant_at &&
           std::chrono::duration<double>(Clock::now() - *grant_.last_grant_at).count() >
               options_.stall_timeout_s;
  }

  int coordinator_lost(std::int64_t k) {
    std::fprintf(stderr,
                 "%s: the coordinator is lost: no grant for %.1f s while waiting at step "
                 "%lld (stopped, dead or cut off); last complete step %lld\n",
                 name_.c_str(), options_.stall_timeout_s, static_cast<long long>(k),
                 static_cast<long long>(completed_));
    component_->finish();
    return kComponentFailed;
  }

  void apply_live_changes() {
    while (live_applied_ < grant_.changes.size())
      membership_.apply(grant_.changes[live_applied_++]);
  }

  int leave(std::uint8_t state, const std::string& reason) {
    component_->finish();
    if (state == ctl::GRANT_END) return kComponentOk;
    std::fprintf(stderr, "%s: stopping after step %lld: %s\n", name_.c_str(),
                 static_cast<long long>(completed_), reason.c_str());
    return stop_requested() ? kComponentInterrupted : kComponentFailed;
  }

  std::string name_;
  ComponentOptions options_;
  const config::Scenario& scenario_;
  std::uint64_t run_id_;
  Inbox inbox_;
  GrantState grant_;
  runtime::Membership membership_;
  std::size_t live_applied_ = 0;
  fd::DomainParticipant* participant_ = nullptr;
  fd::DataWriter* report_writer_ = nullptr;
  fd::DataReader* grant_reader_ = nullptr;
  std::unique_ptr<GrantListener> grant_listener_;
  std::unique_ptr<ScenarioListener> scenario_listener_;
  std::unique_ptr<runtime::Component> component_;
  std::unique_ptr<DdsPorts> ports_;
  ctl::Report report_;
  std::vector<ctl::StepEntry> batch_;
  std::int64_t completed_ = -1;
  int result_ = kComponentOk;
};

}  // namespace

int run_component(const std::string& name, const ComponentOptions& options) {
  install_stop_handlers();
  config::Scenario scenario;
  try {
    scenario = config::load_scenario(options.scenario_path);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "fdisim %s: %s\n", name.c_str(), e.what());
    return kComponentBadInput;
  }
  for (const config::DiagnoserSpec* d : config::external_diagnosers(scenario)) {
    if (d->name != name) continue;
    std::fprintf(stderr,
                 "fdisim %s: %s:%d: diagnoser '%s' is of kind external: fdisim has no "
                 "code for it; start your own process (docs/PROTOCOL.md)\n",
                 name.c_str(),
                 (d->source_file.empty() ? scenario.source_path : d->source_file).c_str(),
                 d->kind_line, name.c_str());
    return kComponentBadInput;
  }
  try {
    Member member(name, options, scenario);
    return member.run();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fdisim %s: %s\n", name.c_str(), e.what());
    return kComponentBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fdisim %s: %s\n", name.c_str(), e.what());
    return kComponentFailed;
  }
}

int run_component_process(const std::string& name, int argc, char** argv) {
  CLI::App app{"fdisim component '" + name + "': one member of a launched run"};
  ComponentOptions o;
  TransportArgs transport;
  app.add_option("scenario", o.scenario_path, "Scenario file (YAML)")->required();
  app.add_option("--domain", o.run.domain, "DDS domain id of the run")
      ->check(CLI::Range(0, kMaxDomain));
  app.add_option("--token", o.run.token, "Run token (partition); default: the domain id");
  add_transport_options(app, transport);
  app.add_option(
      "--credentials", o.run.credentials,
      "This participant's DDS-Security folder (as the launch made it; docs/SECURITY.md)");
  app.add_option("--record-dir", o.record_dir, "Run directory of a component that writes files");
  app.add_option("--join-timeout", o.join_timeout_s,
                 "Seconds to wait for peers and the first grant");
  app.add_option("--stall-timeout", o.stall_timeout_s,
                 "Seconds without a grant from the coordinator that end this member");
  bool token_given = false;
  try {
    app.parse(argc, argv);
    token_given = app.count("--token") > 0;
    apply_transport_options(transport, o.run);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kComponentBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fdisim %s: %s\n", name.c_str(), e.what());
    return kComponentBadInput;
  }
  if (!token_given) o.run.token = static_cast<std::uint64_t>(o.run.domain);
  return run_component(name, o);
}

}  // namespace fdisim::dds
