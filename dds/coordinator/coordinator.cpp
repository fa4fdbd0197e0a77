// SPDX-License-Identifier: MIT
#include "dds/coordinator/coordinator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <set>

#include <CLI/CLI.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <nlohmann/json.hpp>

#include "app/run/run_files.h"
#include "app/run/scores.h"
#include "app/version.h"
#include "components/block_params.h"
#include "config/config_error.h"
#include "config/diagnoser_changes.h"
#include "dds/control.h"
#include "dds/coordinator/heartbeat.h"
#include "dds/coordinator/ledger.h"
#include "dds/scenario_check.h"
#include "dds/transport_options.h"
#include "dds/type_support.h"
#include "dds/wiring.h"
#include "fdisim_ctlPubSubTypes.h"
#include "fdisim_run_controlPubSubTypes.h"
#include "runtime/run_fingerprint.h"

namespace fdisim::coordinator {

namespace fd = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::rtps::InstanceHandle_t;

namespace {

// The latest grant is repeated after this long without one: the members watch the coordinator
// by its grants (component_process.cpp), so a run waiting on one member still shows it is alive.
constexpr auto kGrantRepeat = std::chrono::milliseconds(250);
// How long a member whose run id differs gets to say where its scenario differs.
constexpr auto kForeignGrace = std::chrono::seconds(3);

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// What the middleware threads hand to the coordinator's loop.
struct Event {
  bool liveliness_lost = false;
  bool is_command = false;  ///< an `fdisim ctl` command, not a report
  ctl::Command command;
  ctl::Report report;
  InstanceHandle_t writer;
};

struct Queue {
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<Event> events;
};

class ReportListener final : public fd::DataReaderListener {
 public:
  ReportListener(Queue* q, std::uint64_t run_id, std::uint64_t token)
      : q_(q), run_id_(run_id), token_(token) {}
  void on_data_available(fd::DataReader* reader) override {
    Event e;
    fd::SampleInfo info;
    bool any = false;
    while (reader->take_next_sample(&e.report, &info) == ReturnCode_t::RETCODE_OK) {
      // A report of this token with another run id is a member with another resolved scenario:
      // on_report refuses it by name (a sample of another token is another run's).
      if (!info.valid_data || e.report.token() != token_) continue;
      e.writer = info.publication_handle;
      std::lock_guard<std::mutex> lock(q_->mutex);
      q_->events.push_back(e);
      any = true;
    }
    if (any) q_->cv.notify_all();
  }
  void on_liveliness_changed(fd::DataReader*, const fd::LivelinessChangedStatus& status) override {
    // Fast DDS 2.9 never reported a killed or stopped remote writer's AUTOMATIC liveliness as
    // lost here (measured: SIGKILL, and SIGSTOP for 4 s, left not_alive_count at 0); what it does
    // report is the writer unmatched when its participant's lease expires (alive_count -1). Both
    // mean the same to an unfinished member: it is gone or cut off.
    if (status.not_alive_count_change <= 0 && status.alive_count_change >= 0) return;
    Event e;
    e.liveliness_lost = true;
    e.writer = status.last_publication_handle;
    std::lock_guard<std::mutex> lock(q_->mutex);
    q_->events.push_back(e);
    q_->cv.notify_all();
  }

 private:
  Queue* q_;
  std::uint64_t run_id_;
  std::uint64_t token_;
};

/// `fdisim ctl` commands addressed to this run (token matched by the partition; run id 0
/// means "whatever runs there").
class CommandListener final : public fd::DataReaderListener {
 public:
  CommandListener(Queue* q, std::uint64_t run_id, std::uint64_t token)
      : q_(q), run_id_(run_id), token_(token) {}
  void on_data_available(fd::DataReader* reader) override {
    Event e;
    e.is_command = true;
    fd::SampleInfo info;
    bool any = false;
    while (reader->take_next_sample(&e.command, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || e.command.token() != token_) continue;
      if (e.command.run_id() != 0 && e.command.run_id() != run_id_) continue;
      std::lock_guard<std::mutex> lock(q_->mutex);
      q_->events.push_back(e);
      any = true;
    }
    if (any) q_->cv.notify_all();
  }

 private:
  Queue* q_;
  std::uint64_t run_id_;
  std::uint64_t token_;
};

struct MemberState {
  bool ready = false;
  bool seen = false;  ///< reported at least once (present, maybe still matching)
  bool finished = false;
  long long pid = 0;
  std::string host;
  std::string host_id;  ///< dds::host_id() of the member: its pid is checked when it is ours
  Clock::time_point last_seen = Clock::now();
  std::string detail;
  bool stopped_noted = false;
};

struct Verdict {
  int code = kOk;
  std::string status = "ok";  // ok, failed, interrupted, join_timeout
  std::string error;
  std::string component;
  std::int64_t step = -1;  // the step the failing member did not complete
};

class Coordinator {
 public:
  Coordinator(const Options& o, const config::Scenario& s, const dds::Wiring& w)
      : o_(o),
        s_(s),
        w_(w),
        run_id_(setup::run_id_for(s)),
        ledger_(w.members, s.steps(), o.window),
        membership_(config::membership_of(s)) {
    for (const auto& m : w.members) members_[m];
  }
  ~Coordinator() { dds::delete_participant(participant_); }

  int run() {
    open();
    const auto started = Clock::now();
    if (!admit()) return finish(started);
    run_steps();
    return finish(started);
  }

 private:
  void open() {
    participant_ = dds::make_participant(o_.run, "coordinator");
    fd::PublisherQos pq = fd::PUBLISHER_QOS_DEFAULT;
    pq.partition().push_back(dds::partition_of(o_.run).c_str());
    fd::SubscriberQos sq = fd::SUBSCRIBER_QOS_DEFAULT;
    sq.partition().push_back(dds::partition_of(o_.run).c_str());
    fd::Publisher* pub = participant_->create_publisher(pq);
    fd::Subscriber* sub = participant_->create_subscriber(sq);
    fd::TypeSupport report_type(new dds::CheckedPubSubType<ctl::ReportPubSubType>());
    fd::TypeSupport grant_type(new dds::CheckedPubSubType<ctl::GrantPubSubType>());
    report_type.register_type(participant_);
    grant_type.register_type(participant_);
    fd::Topic* rt = participant_->create_topic(dds::kReportTopic, report_type.get_type_name(),
                                               fd::TOPIC_QOS_DEFAULT);
    fd::Topic* gt = participant_->create_topic(dds::kGrantTopic, grant_type.get_type_name(),
                                               fd::TOPIC_QOS_DEFAULT);
    listener_ = std::make_unique<ReportListener>(&queue_, run_id_, o_.run.token);
    reader_ = sub->create_datareader(rt, dds::report_reader_qos(), listener_.get());
    writer_ = pub->create_datawriter(gt, dds::grant_writer_qos());
    if (!reader_ || !writer_) throw std::runtime_error("cannot create the coordinator's endpoints");
    fd::TypeSupport command_type(new dds::CheckedPubSubType<ctl::CommandPubSubType>());
    fd::TypeSupport ack_type(new dds::CheckedPubSubType<ctl::CommandAckPubSubType>());
    command_type.register_type(participant_);
    ack_type.register_type(participant_);
    fd::Topic* ct = participant_->create_topic(dds::kCtlCommandTopic, command_type.get_type_name(),
                                               fd::TOPIC_QOS_DEFAULT);
    fd::Topic* at = participant_->create_topic(dds::kCtlAckTopic, ack_type.get_type_name(),
                                               fd::TOPIC_QOS_DEFAULT);
    command_listener_ = std::make_unique<CommandListener>(&queue_, run_id_, o_.run.token);
    command_reader_ = sub->create_datareader(ct, dds::ctl_reader_qos(), command_listener_.get());
    ack_writer_ = pub->create_datawriter(at, dds::ctl_ack_writer_qos());
    if (!command_reader_ || !ack_writer_)
      throw std::runtime_error("cannot create the ctl endpoints");
    // The text the run id hashes, for a member whose own run id differs (it names the key).
    fd::TypeSupport scenario_type(new dds::CheckedPubSubType<ctl::ResolvedScenarioPubSubType>());
    scenario_type.register_type(participant_);
    fd::Topic* st = participant_->create_topic(dds::kScenarioTopic, scenario_type.get_type_name(),
                                               fd::TOPIC_QOS_DEFAULT);
    scenario_writer_ = pub->create_datawriter(st, dds::grant_writer_qos());
    if (!scenario_writer_) throw std::runtime_error("cannot create the scenario writer");
    ctl::ResolvedScenario text;
    text.run_id(run_id_);
    text.token(o_.run.token);
    text.protocol(ctl::PROTOCOL_VERSION);
    text.text(dds::run_id_text(s_));
    scenario_writer_->write(&text);
    // Announce the run before admitting anyone: a member that is not fdisim's own (an
    // external process, docs/PROTOCOL.md) learns the run id from this durable sample.
    grant(ctl::GRANT_RUN, -1, "announce");
  }

  // A live change goes to the first step of its diagnoser beyond every step granted so far:
  // no member has computed it, and the grant that first covers it carries the change.
  void on_command(const ctl::Command& c) {
    ctl::CommandAck ack;
    ack.run_id(run_id_);
    ack.token(o_.run.token);
    ack.request_id(c.request_id());
    ack.granted_step(granted_);
    ack.step(-1);
    ack.accepted(false);
    const std::string name = c.diagnoser().to_string();
    if (c.action() == ctl::COMMAND_STATUS) {
      std::string text = "run " + runtime::to_hex(run_id_) + " granted through step " +
                         std::to_string(granted_) + " of " + std::to_string(s_.steps()) +
                         "; changes:";
      for (const runtime::MembershipChange& m : membership_.changes()) {
        text += " " + std::string(runtime::action_name(m.action)) + " " + m.name + "@" +
                std::to_string(m.step);
      }
      if (membership_.changes().empty()) text += " none";
      ack.accepted(true);
      ack.message(text.substr(0, 1000));
      ack_writer_->write(&ack);
      return;
    }
    runtime::MembershipChange m;
    m.name = name;
    m.action = c.action() == ctl::COMMAND_ADD      ? runtime::MembershipChange::Action::add
               : c.action() == ctl::COMMAND_REMOVE ? runtime::MembershipChange::Action::remove
                                                   : runtime::MembershipChange::Action::activate;
    m.step = membership_.boundary_at_or_after(name, granted_ + 1);
    std::string error;
    if (c.action() > ctl::COMMAND_STATUS) {
      error = "unknown command action " + std::to_string(c.action());
    } else if (verdict_.code != kOk || finishing_) {
      error = "the run is ending";
    } else if (m.step > s_.steps()) {
      error = "the run has granted its last step (" + std::to_string(s_.steps()) +
              "): no step left to change anything at";
    } else {
      try {
        membership_.apply(m);
      } catch (const std::invalid_argument& e) {
        error = e.what();
      }
    }
    if (!error.empty()) {
      std::fprintf(stderr, "coordinator: ctl %s '%s' refused: %s\n", runtime::action_name(m.action),
                   name.c_str(), error.c_str());
      ack.message(error.substr(0, 1000));
      ack_writer_->write(&ack);
      return;
    }
    live_.push_back(m);
    std::printf("coordinator: ctl: %s '%s' at step %lld (t = %.3f s; granted through %lld)\n",
                runtime::action_name(m.action), name.c_str(), static_cast<long long>(m.step),
                static_cast<double>(m.step * s_.dt_ns) * 1e-9, static_cast<long long>(granted_));
    std::fflush(stdout);
    ack.accepted(true);
    ack.step(m.step);
    ack.message((std::string(runtime::action_name(m.action)) + " '" + name + "' at step " +
                 std::to_string(m.step))
                    .substr(0, 1000));
    ack_writer_->write(&ack);
  }

  void grant(std::uint8_t state, std::int64_t up_to, const std::string& reason = "") {
    ctl::Grant g;
    g.run_id(run_id_);
    g.token(o_.run.token);
    g.protocol(ctl::PROTOCOL_VERSION);
    g.state(state);
    g.up_to_step(up_to);
    g.reason(reason.substr(0, 250));
    for (const runtime::MembershipChange& c : live_) g.changes().push_back(dds::to_msg(c));
    writer_->write(&g);
    granted_ = up_to;
    granted_at_ = Clock::now();
  }

  // Drains events; returns false when the run must end (verdict_ set).
  bool drain(std::unique_lock<std::mutex>& lock) {
    while (!queue_.events.empty()) {
      Event e = std::move(queue_.events.front());
      queue_.events.pop_front();
      lock.unlock();
      if (e.is_command) {
        on_command(e.command);
        lock.lock();
        continue;
      }
      const bool go_on = e.liveliness_lost ? on_liveliness_lost(e.writer) : on_report(e);
      lock.lock();
      if (!go_on) return false;
    }
    return true;
  }

  bool on_report(const Event& e) {
    const std::string name = e.report.member().to_string();
    auto it = members_.find(name);
    if (it == members_.end()) {
      if (unknown_.insert(name).second) {
        std::fprintf(stderr, "coordinator: ignoring '%s', not a member of this scenario\n",
                     name.c_str());
      }
      return true;
    }
    if (e.report.protocol() != ctl::PROTOCOL_VERSION) {
      fail(kFailed, "failed", name, 0,
           "component '" + name + "' speaks fdisim protocol " +
               std::to_string(e.report.protocol()) + ", this run speaks " +
               std::to_string(ctl::PROTOCOL_VERSION) + " (docs/PROTOCOL.md): refused");
      return false;
    }
    if (e.report.run_id() != run_id_) {
      // A member's run id is the hash of its own resolved scenario (an external process takes
      // the announced one): another one means other scenario or aircraft files on its host.
      // The member compares its text with rt/fdisim/scenario and says FAILED with the first
      // differing key; without that within kForeignGrace, the refusal names no key.
      if (e.report.kind() == ctl::REPORT_FAILED) {
        refuse_foreign(name, e.report.run_id(), e.report.detail().to_string());
        return false;
      }
      foreign_.emplace(name, std::make_pair(Clock::now(), e.report.run_id()));
      return true;
    }
    foreign_.erase(name);  // e.g. an external process that reported before it knew the run id
    MemberState& m = it->second;
    writers_[e.writer] = name;
    m.last_seen = Clock::now();
    m.pid = e.report.pid();
    m.host = e.report.host().to_string();
    m.host_id = e.report.host_id().to_string();
    m.detail = e.report.detail().to_string();
    m.stopped_noted = false;
    m.seen = true;
    const auto kind = e.report.kind();
    if (kind == ctl::REPORT_READY) {
      if (!m.ready) {
        m.ready = true;
        std::printf("coordinator: %s ready (pid %lld on %s)\n", name.c_str(), m.pid,
                    m.host.c_str());
        std::fflush(stdout);
      }
      return true;
    }
    if (const std::string why = implausible_report(name, e.report); !why.empty()) {
      fail(kFailed, "failed", name, ledger_.completed(name) + 1,
           "component '" + name + "': " + why + " (a broken or forged report: refused)");
      return false;
    }
    std::vector<std::pair<std::int64_t, std::uint64_t>> digests;
    for (const auto& entry : e.report.steps()) digests.emplace_back(entry.step(), entry.digest());
    ledger_.report(name, e.report.completed_step(), digests);
    if (kind == ctl::REPORT_FINISHED) m.finished = true;
    if (kind == ctl::REPORT_FAILED) {
      fail(kFailed, "failed", name, ledger_.completed(name) + 1,
           "component '" + name + "' failed at step " +
               std::to_string(ledger_.completed(name) + 1) + ": " + m.detail);
      return false;
    }
    return true;
  }

  // What no honest member reports (issue 24): a step beyond what it was granted (a member
  // with divider d completes up to the grant + d - 1), or FINISHED before the last step.
  std::string implausible_report(const std::string& name, const ctl::Report& r) const {
    const std::int64_t may =
        std::min<std::int64_t>(granted_ + w_.dividers.at(name) - 1, s_.steps());
    std::int64_t furthest = r.completed_step();
    for (const auto& entry : r.steps()) {
      furthest = std::max<std::int64_t>(furthest, static_cast<std::int64_t>(entry.step()));
    }
    if (furthest > may) {
      return "reported step " + std::to_string(furthest) + ", beyond its grant of step " +
             std::to_string(may);
    }
    if (r.kind() == ctl::REPORT_FINISHED && r.completed_step() < s_.steps()) {
      return "reported FINISHED at step " + std::to_string(r.completed_step()) +
             ", before the last step " + std::to_string(s_.steps());
    }
    return "";
  }

  void refuse_foreign(const std::string& name, std::uint64_t its_run_id, const std::string& why) {
    fail(kFailed, "failed", name, 0,
         "component '" + name + "' has another resolved scenario (run id " +
             runtime::to_hex(its_run_id) + ", this run's " + runtime::to_hex(run_id_) + ")" +
             (why.empty() ? "" : ": " + why) + ": refused");
  }

  /// Whether the member's pid can be checked here (same kernel boot and pid namespace).
  bool local(const MemberState& m) const { return !host_id_.empty() && m.host_id == host_id_; }

  bool on_liveliness_lost(const InstanceHandle_t& writer) {
    auto w = writers_.find(writer);
    if (w == writers_.end()) return true;
    const std::string& name = w->second;
    MemberState& m = members_[name];
    if (m.finished) return true;
    if (local(m)) {
      const dds::ProcessState ps = dds::process_state(m.pid);
      if (ps.alive) {
        // Stopped (SIGSTOP) or starved, not dead: the stall timeout decides.
        std::fprintf(stderr, "coordinator: %s lost liveliness but pid %lld is alive%s\n",
                     name.c_str(), m.pid, ps.stopped ? " (stopped)" : "");
        return true;
      }
    }
    const std::int64_t c = ledger_.completed(name);
    fail(kFailed, "failed", name, c + 1,
         "component '" + name + "' crashed (lost liveliness" +
             (m.host.empty() ? "" : " on " + m.host) + ") at step " + std::to_string(c + 1) +
             "; last complete step " + std::to_string(ledger_.complete_through()));
    return false;
  }

  /// Ends the run naming the first local member found stopped (SIGSTOP, a debugger), if any,
  /// with `consequence` (what the coordinator saw first) in the message. False when none is.
  bool blame_stopped_member(const std::string& consequence) {
    for (const auto& [name, m] : members_) {
      if (m.finished || !local(m)) continue;
      if (!dds::process_state(m.pid).stopped) continue;
      const std::int64_t c = ledger_.completed(name);
      fail(kFailed, "failed", name, c + 1,
           "component '" + name + "' stalled: process " + std::to_string(m.pid) +
               " is stopped at step " + std::to_string(c + 1) + " (" + consequence +
               "); last complete step " + std::to_string(ledger_.complete_through()));
      return true;
    }
    return false;
  }

  void fail(int code, const std::string& status, const std::string& who, std::int64_t step,
            const std::string& error) {
    verdict_.code = code;
    verdict_.status = status;
    verdict_.component = who;
    verdict_.step = step;
    verdict_.error = error;
  }

  bool admit() {
    const auto deadline =
        Clock::now() + std::chrono::milliseconds(static_cast<long long>(o_.join_timeout_s * 1000));
    bool hinted = false;
    std::unique_lock<std::mutex> lock(queue_.mutex);
    for (;;) {
      if (!drain(lock)) return false;
      for (const auto& [name, seen] : foreign_) {
        if (Clock::now() - seen.first > kForeignGrace) {
          refuse_foreign(name, seen.second, "");
          return false;
        }
      }
      std::string waiting;
      for (const auto& [name, m] : members_) {
        if (!m.ready) waiting += (waiting.empty() ? "" : ", ") + name;
      }
      if (waiting.empty()) return true;
      if (dds::stop_requested()) {
        fail(kInterrupted, "interrupted", "", -1, "interrupted while waiting for members");
        return false;
      }
      if (Clock::now() > deadline) {
        std::string absent, unready;
        for (const auto& [name, m] : members_) {
          if (!m.seen)
            absent += (absent.empty() ? "" : ", ") + name;
          else if (!m.ready)
            unready += (unready.empty() ? "" : "; ") + name + ": " + m.detail;
        }
        const std::string where = " (domain " + std::to_string(o_.run.domain) + ", token " +
                                  std::to_string(o_.run.token) + ")";
        fail(kJoinTimeout, "join_timeout", absent.empty() ? waiting : absent, -1,
             absent.empty() ? "member(s) " + waiting + " joined but did not become ready within " +
                                  fmt(o_.join_timeout_s) + " s (" + unready + ")" + where
                            : "member(s) " + absent + " did not join within " +
                                  fmt(o_.join_timeout_s) + " s" + where);
        return false;
      }
      if (!hinted &&
          Clock::now() > deadline - std::chrono::milliseconds(
                                        static_cast<long long>(o_.join_timeout_s * 1000) - 1500)) {
        hinted = true;
        std::printf("coordinator: waiting for %s (domain %d, token %llu)\n", waiting.c_str(),
                    o_.run.domain, static_cast<unsigned long long>(o_.run.token));
        std::fflush(stdout);
      }
      heartbeat_.beat(-1);
      queue_.cv.wait_for(lock, std::chrono::milliseconds(50));
    }
  }

  static std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return b;
  }

  std::int64_t paced_limit(Clock::time_point start) const {
    if (o_.speed <= 0) return s_.steps();
    const double sim_ns = since(start) * o_.speed * 1e9;
    return static_cast<std::int64_t>(std::floor(sim_ns / static_cast<double>(s_.dt_ns)));
  }

  void run_steps() {
    const auto start = Clock::now();
    run_start_ = start;
    for (auto& [name, m] : members_) m.last_seen = start;
    grant(ctl::GRANT_RUN, std::min(ledger_.grant(), paced_limit(start)));
    const std::int64_t step_of_grant = std::max<std::int64_t>(1, o_.window / 4);
    const auto tick = std::chrono::milliseconds(o_.speed > 0 ? 5 : 50);
    std::int64_t progress_step = -1;
    auto progress_at = Clock::now();
    std::unique_lock<std::mutex> lock(queue_.mutex);
    auto turned_at = Clock::now();
    for (;;) {
      if (!drain(lock)) return;
      heartbeat_.beat(ledger_.complete_through());
      // Not scheduled for longer than the stall timeout (SIGSTOP, a starved host): the members'
      // silence is ours, not theirs. Their clocks restart instead of blaming the one behind.
      if (since(turned_at) > o_.stall_timeout_s) {
        std::fprintf(stderr,
                     "coordinator: did not run for %s s (stopped or starved) at step %lld; "
                     "the members' stall timers restart\n",
                     fmt(since(turned_at)).c_str(),
                     static_cast<long long>(ledger_.complete_through()));
        for (auto& [name, m] : members_) m.last_seen = Clock::now();
        progress_at = Clock::now();
      }
      turned_at = Clock::now();
      const std::int64_t target = std::min(ledger_.grant(), paced_limit(start));

      if (target > granted_ &&
          (target - granted_ >= step_of_grant || target == s_.steps() || o_.speed > 0 ||
           target - ledger_.complete_through() <= step_of_grant)) {
        lock.unlock();
        grant(ctl::GRANT_RUN, target);
        lock.lock();
      } else if (Clock::now() - granted_at_ >= kGrantRepeat) {
        lock.unlock();
        grant(ctl::GRANT_RUN, granted_);  // the members' sign that it is alive
        lock.lock();
      }
      bool all_finished = ledger_.all_done();
      for (const auto& [name, m] : members_) all_finished = all_finished && m.finished;
      if (all_finished) {
        wall_s_ = since(start);
        return;
      }
      if (dds::stop_requested()) {
        fail(kInterrupted, "interrupted", "", ledger_.complete_through() + 1,
             "interrupted (signal " + std::to_string(dds::stop_signal()) + ") after step " +
                 std::to_string(ledger_.complete_through()));
        return;
      }
      // Crash: on this host the member's pid tells at once (DDS liveliness covers other hosts).
      for (const auto& [name, m] : members_) {
        if (m.finished || !local(m)) continue;
        if (!dds::process_state(m.pid).alive) {
          // A stopped member holding a shared-memory lock makes a healthy peer abort
          // ("Interprocess mutex timeout"): blame the stopped one, the cause.
          if (blame_stopped_member("'" + name + "' exited (process " + std::to_string(m.pid) +
                                   " gone)")) {
            return;
          }
          const std::int64_t c = ledger_.completed(name);
          fail(kFailed, "failed", name, c + 1,
               "component '" + name + "' crashed (process " + std::to_string(m.pid) +
                   " gone) at step " + std::to_string(c + 1) + "; last complete step " +
                   std::to_string(ledger_.complete_through()));
          return;
        }
      }
      for (const auto& [name, m] : members_) {
        if (m.finished) continue;
        const double silent = std::chrono::duration<double>(Clock::now() - m.last_seen).count();
        if (silent > o_.stall_timeout_s) {
          // Peers waiting on a stopped member fall silent too: name the stopped one.
          if (blame_stopped_member("'" + name + "' silent for " + fmt(silent) + " s")) return;
          const std::int64_t c = ledger_.completed(name);
          fail(kFailed, "failed", name, c + 1,
               "component '" + name + "' stalled: no report for " + fmt(silent) + " s at step " +
                   std::to_string(c + 1) + "; last complete step " +
                   std::to_string(ledger_.complete_through()));
          return;
        }
      }
      // No report can also hide a run that no longer moves (every member alive and waiting):
      // blame the member furthest behind, with what it says it waits for.
      if (ledger_.complete_through() != progress_step) {
        progress_step = ledger_.complete_through();
        progress_at = Clock::now();
      } else if (since(progress_at) > o_.stall_timeout_s) {
        std::string who = members_.begin()->first;
        for (const auto& [name, m] : members_) {
          if (ledger_.completed(name) < ledger_.completed(who)) who = name;
        }
        const std::int64_t c = ledger_.completed(who);
        fail(kFailed, "failed", who, c + 1,
             "component '" + who + "' stalled: no progress for " + fmt(since(progress_at)) +
                 " s at step " + std::to_string(c + 1) + " (" + members_[who].detail +
                 "); last complete step " + std::to_string(ledger_.complete_through()));
        return;
      }
      queue_.cv.wait_for(lock, tick);
    }
  }

  int finish(Clock::time_point started) {
    if (wall_s_ == 0) wall_s_ = run_start_ == Clock::time_point{} ? 0.0 : since(run_start_);
    const bool ok = verdict_.code == kOk;
    finishing_ = true;
    grant(ok ? ctl::GRANT_END : ctl::GRANT_ABORT, granted_, ok ? "end of run" : verdict_.error);
    // Dead or stopped members never acknowledge: do not wait long for them after a failure
    // (the launch's SIGTERM also makes a member flush and leave).
    writer_->wait_for_acknowledgments(ok ? eprosima::fastrtps::Duration_t(1, 0)
                                         : eprosima::fastrtps::Duration_t(0, 100'000'000));
    heartbeat_.beat(ledger_.complete_through(), true);
    if (!o_.run_dir.empty()) write_files(since(started));
    const double sim_s =
        static_cast<double>(std::max<std::int64_t>(0, ledger_.complete_through()) * s_.dt_ns) *
        1e-9;
    if (ok) {
      std::printf(
          "coordinator: run complete: steps %lld, sim %.3f s, wall %.3f s (%.1fx real "
          "time), fingerprint %s\n",
          static_cast<long long>(ledger_.complete_through()), sim_s, wall_s_,
          wall_s_ > 0 ? sim_s / wall_s_ : 0.0, runtime::to_hex(ledger_.fingerprint()).c_str());
    } else {
      std::fprintf(stderr, "coordinator: run %s: %s\n", verdict_.status.c_str(),
                   verdict_.error.c_str());
    }
    std::fflush(stdout);
    return verdict_.code;
  }

  void write_files(double total_s) {
    using nlohmann::ordered_json;
    // The record of the changes: the resolved scenario holds the whole schedule (scheduled
    // and live, at their steps), so `fdisim run RUN/scenario.yaml` replays the run.
    config::Scenario resolved = s_;
    resolved.diagnoser_changes.clear();
    for (const runtime::MembershipChange& c : membership_.changes()) {
      resolved.diagnoser_changes.push_back({runtime::action_name(c.action), c.name, c.step});
    }
    run::write_resolved_scenario(o_.run_dir, resolved);
    run::write_diagnoser_changes(o_.run_dir, s_, membership_.changes());
    const std::string fp = runtime::to_hex(ledger_.fingerprint());
    ordered_json m;
    m["fdisim_version"] = kVersion;
    m["git_commit"] = kGitCommit;
    m["compiler"] = kCompiler;
    m["build_type"] = kBuildType;
    m["scenario"] = s_.name;
    m["scenario_file"] = s_.source_path;
    m["aircraft_file"] = s_.aircraft_path;
    m["mode"] = "launch";
    m["transport"] = dds::to_string(o_.run.transport);
    m["domain"] = o_.run.domain;
    m["token"] = o_.run.token;
    m["window"] = o_.window;
    m["seed"] = s_.seed;
    m["run_id"] = runtime::to_hex(run_id_);
    m["dt_ns"] = s_.dt_ns;
    m["steps"] = ledger_.complete_through();
    ordered_json members = ordered_json::array();
    for (const auto& [name, ms] : members_) {
      members.push_back(
          {{"name", name}, {"pid", ms.pid}, {"host", ms.host}, {"divider", w_.dividers.at(name)}});
    }
    m["members"] = members;
    m["membership_changes"] =
        ordered_json::parse(run::membership_changes_json(s_, membership_.changes()));
    ordered_json live = ordered_json::array();
    for (const runtime::MembershipChange& c : live_) {
      live.push_back(
          {{"step", c.step}, {"action", runtime::action_name(c.action)}, {"diagnoser", c.name}});
    }
    m["live_changes"] = live;
    m["fingerprint"] = fp;
    std::ofstream(o_.run_dir + "/manifest.json") << m.dump(2) << "\n";

    ordered_json j;
    j["scenario"] = s_.name;
    j["mode"] = "launch";
    j["verdict"] = verdict_.status;
    if (verdict_.code != kOk) {
      j["error"] = verdict_.error;
      j["failed_component"] = verdict_.component;
      j["failed_step"] = verdict_.step;
    }
    j["steps"] = ledger_.complete_through();
    j["planned_steps"] = s_.steps();
    const double sim_s =
        static_cast<double>(std::max<std::int64_t>(0, ledger_.complete_through()) * s_.dt_ns) *
        1e-9;
    j["sim_time_s"] = sim_s;
    j["wall_time_s"] = wall_s_;
    j["total_time_s"] = total_s;
    j["real_time_factor"] = wall_s_ > 0 ? sim_s / wall_s_ : 0.0;
    j["fingerprint"] = fp;
    j["last_complete_step"] = ledger_.complete_through();
    ordered_json done = ordered_json::object();
    for (const auto& name : w_.members) done[name] = ledger_.completed(name);
    j["completed_step"] = done;
    add_scores(j);
    std::ofstream(o_.run_dir + "/summary.json") << j.dump(2) << "\n";
  }

  // The trim and the scoring step over what the recorder wrote into the run directory
  // (run::score_run_directory), as summary_json() writes them in one process. After a complete
  // run only: after a failure the files may hold steps beyond the last complete one, so a
  // failed or interrupted run's summary has neither.
  void add_scores(nlohmann::ordered_json& j) const {
    if (verdict_.code != kOk) return;
    RunResult r;
    r.steps = s_.steps();
    r.dt_ns = s_.dt_ns;
    r.run_id = run_id_;
    r.trim = setup::trim_for(s_);
    try {
      const bool records =
          std::any_of(w_.declarations.begin(), w_.declarations.end(),
                      [](const runtime::ComponentDecl& d) { return d.writes_files; });
      if (!run::score_run_directory(o_.run_dir, s_, membership_, r.trim, r) && records) {
        std::fprintf(stderr,
                     "coordinator: nothing recorded in %s: no flight metrics in the "
                     "summary\n",
                     o_.run_dir.c_str());
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "coordinator: no scores in the summary: %s\n", e.what());
    }
    const auto part = nlohmann::ordered_json::parse(run::summary_json(s_, r));
    for (const char* key : {"trim", "flight", "diagnosis"}) {
      if (part.contains(key)) j[key] = part[key];
    }
  }

  Options o_;
  HeartbeatWriter heartbeat_{o_.heartbeat_fd};
  const config::Scenario& s_;
  const dds::Wiring& w_;
  std::uint64_t run_id_;
  Ledger ledger_;
  std::map<std::string, MemberState> members_;
  std::map<InstanceHandle_t, std::string> writers_;
  std::set<std::string> unknown_;
  /// Members whose reports carry another run id: when first seen, and that run id.
  std::map<std::string, std::pair<Clock::time_point, std::uint64_t>> foreign_;
  Queue queue_;
  Verdict verdict_;
  std::int64_t granted_ = -1;
  Clock::time_point granted_at_{};
  std::string host_id_ = dds::host_id();
  double wall_s_ = 0;
  Clock::time_point run_start_{};
  fd::DomainParticipant* participant_ = nullptr;
  std::unique_ptr<ReportListener> listener_;
  fd::DataReader* reader_ = nullptr;
  fd::DataWriter* writer_ = nullptr;
  fd::DataWriter* scenario_writer_ = nullptr;
  runtime::Membership membership_;
  std::vector<runtime::MembershipChange> live_;  // granted live changes, in the order received
  bool finishing_ = false;
  std::unique_ptr<CommandListener> command_listener_;
  fd::DataReader* command_reader_ = nullptr;
  fd::DataWriter* ack_writer_ = nullptr;
};

}  // namespace

int run(const Options& o) {
  dds::install_stop_handlers();
  config::Scenario scenario;
  try {
    scenario = config::load_scenario(o.scenario_path);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "coordinator: %s\n", e.what());
    return kBadInput;
  }
  dds::Wiring wiring;
  try {
    wiring = dds::wiring_of(scenario);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coordinator: %s: %s\n", o.scenario_path.c_str(), e.what());
    return kBadInput;
  }
  try {
    Coordinator c(o, scenario, wiring);
    return c.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coordinator: %s\n", e.what());
    return kFailed;
  }
}

int run_process(int argc, char** argv) {
  CLI::App app{"fdisim coordinator: admits the members, grants time, folds the fingerprint"};
  Options o;
  dds::TransportArgs transport;
  bool realtime = false;
  app.add_option("scenario", o.scenario_path, "Scenario file (YAML)")->required();
  app.add_option("--domain", o.run.domain, "DDS domain id")->check(CLI::Range(0, dds::kMaxDomain));
  app.add_option("--token", o.run.token, "Run token (partition); default: the domain id");
  dds::add_transport_options(app, transport);
  app.add_option(
      "--credentials", o.run.credentials,
      "This participant's DDS-Security folder (as the launch made it; docs/SECURITY.md)");
  app.add_option("--run-dir", o.run_dir, "Folder for scenario.yaml, manifest.json, summary.json");
  app.add_option("--join-timeout", o.join_timeout_s, "Seconds for every member to join");
  app.add_option("--stall-timeout", o.stall_timeout_s, "Seconds without a report that end the run");
  app.add_option("--window", o.window, "Grant window [steps]; 1 = lockstep")
      ->check(CLI::Range(1, 512));
  app.add_option("--speed", o.speed, "Pace at this factor of real time (0: as fast as possible)");
  app.add_flag("--realtime", realtime, "Pace at real time (--speed 1)");
  app.add_option("--heartbeat-fd", o.heartbeat_fd,
                 "An inherited pipe for the launch's watch of this coordinator");
  try {
    app.parse(argc, argv);
    dds::apply_transport_options(transport, o.run);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "coordinator: %s\n", e.what());
    return kBadInput;
  }
  if (app.count("--token") == 0) o.run.token = static_cast<std::uint64_t>(o.run.domain);
  if (realtime) o.speed = 1.0;
  return run(o);
}

}  // namespace fdisim::coordinator
