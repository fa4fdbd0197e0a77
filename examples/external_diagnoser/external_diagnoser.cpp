// SPDX-License-Identifier: MIT
// An FDI scheme in its own process that joins `fdisim launch` as diagnoser `--name`, written
// from docs/PROTOCOL.md and the types fastddsgen generates from idl/ only (it links no fdisim
// library). The scheme: in straight and level flight the body rates stay near zero, so a rate
// gyro whose low-passed reading stays beyond a threshold is declared faulty.
//
//   external_diagnoser --domain D [--token T] --last-step N [--name ext] [--rate-divider 4]
//       [--sensors-divider 1] [--base-rate-hz 200] [--profile deploy/dds/localhost.xml]
//       [--threshold-deg-s 2] [--time-constant-s 1] [--confirm-steps 10] [--join-timeout 30]
//       [--credentials DIR]   (the folder the launch printed for this diagnoser; docs/SECURITY.md)
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "digest.h"
#include "fdisim_diagnosisPubSubTypes.h"
#include "fdisim_msgsPubSubTypes.h"
#include "fdisim_run_controlPubSubTypes.h"

namespace {

namespace fd = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using namespace fdisim;  // the generated modules: fdisim::msg, fdisim::ctl
using Clock = std::chrono::steady_clock;

struct Options {
  int domain = -1;
  unsigned long long token = 0;
  bool token_given = false;
  std::string name = "ext";
  long long last_step = -1;
  int divider = 4;
  int sensors_divider = 1;
  double base_rate_hz = 200;
  std::string profile;
  std::string credentials;  ///< empty: a launch without --secure
  double threshold_radps = 2.0 * M_PI / 180.0;
  double time_constant_s = 1.0;
  int confirm_steps = 10;
  double join_timeout_s = 30;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument("option " + a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--domain")
      o.domain = std::stoi(v);
    else if (a == "--token")
      o.token = std::stoull(v), o.token_given = true;
    else if (a == "--name")
      o.name = v;
    else if (a == "--last-step")
      o.last_step = std::stoll(v);
    else if (a == "--rate-divider")
      o.divider = std::stoi(v);
    else if (a == "--sensors-divider")
      o.sensors_divider = std::stoi(v);
    else if (a == "--base-rate-hz")
      o.base_rate_hz = std::stod(v);
    else if (a == "--profile")
      o.profile = v;
    else if (a == "--credentials")
      o.credentials = v;
    else if (a == "--threshold-deg-s")
      o.threshold_radps = std::stod(v) * M_PI / 180.0;
    else if (a == "--time-constant-s")
      o.time_constant_s = std::stod(v);
    else if (a == "--confirm-steps")
      o.confirm_steps = std::stoi(v);
    else if (a == "--join-timeout")
      o.join_timeout_s = std::stod(v);
    else
      throw std::invalid_argument("unknown option " + a);
  }
  if (o.domain < 0 || o.last_step < 0 || o.divider < 1 || o.sensors_divider < 1) {
    throw std::invalid_argument("--domain and --last-step are required; dividers >= 1");
  }
  if (!o.token_given) o.token = static_cast<unsigned long long>(o.domain);  // as fdisim launch
  return o;
}

/// PROTOCOL.md section 4.1: "<kernel boot id>/<pid namespace inode>", where our pid is valid.
std::string host_id() {
  std::ifstream boot("/proc/sys/kernel/random/boot_id");
  std::string id;
  struct stat ns {};
  if (!std::getline(boot, id) || ::stat("/proc/self/ns/pid", &ns) != 0) return "";
  return id + "/" + std::to_string(static_cast<unsigned long long>(ns.st_ino));
}

/// What the middleware threads hand to the stepping thread.
struct Inbox {
  std::mutex mutex;
  std::condition_variable cv;
  bool announced = false;  // a grant of this token arrived: run_id is known
  unsigned long long run_id = 0;
  long long granted = -1;  // highest up_to_step of a RUN grant
  std::uint8_t state = ctl::GRANT_RUN;
  std::string reason;
  std::map<long long, msg::SensorReadings> readings;  // by header.step, this run only
};

class GrantListener final : public fd::DataReaderListener {
 public:
  GrantListener(Inbox* in, unsigned long long token) : in_(in), token_(token) {}
  void on_data_available(fd::DataReader* reader) override {
    ctl::Grant g;
    fd::SampleInfo info;
    while (reader->take_next_sample(&g, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || g.token() != token_) continue;
      std::lock_guard<std::mutex> lock(in_->mutex);
      if (g.protocol() != ctl::PROTOCOL_VERSION) {  // PROTOCOL.md section 4.1
        in_->state = ctl::GRANT_ABORT;
        in_->reason = "the coordinator speaks fdisim protocol " + std::to_string(g.protocol()) +
                      ", this process " + std::to_string(ctl::PROTOCOL_VERSION);
        continue;
      }
      in_->announced = true;
      in_->run_id = g.run_id();
      if (g.up_to_step() > in_->granted) in_->granted = g.up_to_step();
      if (g.state() != ctl::GRANT_RUN) {
        in_->state = g.state();
        in_->reason = g.reason().to_string();
      }
    }
    in_->cv.notify_all();
  }

 private:
  Inbox* in_;
  unsigned long long token_;
};

class ReadingsListener final : public fd::DataReaderListener {
 public:
  explicit ReadingsListener(Inbox* in) : in_(in) {}
  void on_data_available(fd::DataReader* reader) override {
    fd::SampleInfo info;
    while (reader->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(in_->mutex);
      if (in_->announced && scratch_.header().run_id() != in_->run_id) continue;  // another run
      in_->readings[static_cast<long long>(scratch_.header().step())] = scratch_;
    }
    in_->cv.notify_all();
  }

 private:
  Inbox* in_;
  msg::SensorReadings scratch_;
};

/// PROTOCOL.md "QoS": data topics RELIABLE, KEEP_ALL (bounded), VOLATILE.
template <class Qos>
void data_qos(Qos& q) {
  q.reliability().kind = fd::RELIABLE_RELIABILITY_QOS;
  q.history().kind = fd::KEEP_ALL_HISTORY_QOS;
  q.durability().kind = fd::VOLATILE_DURABILITY_QOS;
  q.resource_limits().max_samples = 1024;
  q.resource_limits().max_instances = 1;
  q.resource_limits().max_samples_per_instance = 1024;
}

/// The p/q/r low-pass threshold (same scheme as examples/residual_threshold).
struct Scheme {
  double alpha = 0;
  double threshold = 0;
  int confirm = 0;
  double filtered[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};

  void step(const msg::SensorReadings& r, msg::Diagnosis& out) {
    out.fault_detected(false);
    out.isolated_target(-1);
    out.under_test(-1);
    out.signal_count(4);
    for (int axis = 0; axis < 3; ++axis) {
      filtered[axis] += alpha * (r.gyro_B_radps()[axis] - filtered[axis]);
      count[axis] = std::abs(filtered[axis]) > threshold ? count[axis] + 1 : 0;
      out.signals()[axis] = filtered[axis];
      if (count[axis] >= confirm) {
        out.fault_detected(true);
        if (out.isolated_target() < 0) out.isolated_target(static_cast<short>(axis));
      }
    }
    out.signals()[3] = threshold;
  }
};

class Member {
 public:
  explicit Member(const Options& o)
      : o_(o), grant_listener_(&in_, o.token), readings_listener_(&in_) {}
  ~Member() {
    if (participant_ != nullptr) {
      participant_->delete_contained_entities();
      fd::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    }
  }

  int run() {
    open();
    if (!join()) return 1;
    return step_loop();
  }

 private:
  // Fast DDS's builtin DDS-Security plugins on the files the launch made (docs/SECURITY.md).
  void add_security(fd::DomainParticipantQos& qos) const {
    char abs[4096];
    if (::realpath(o_.credentials.c_str(), abs) == nullptr) {
      throw std::runtime_error("cannot read credentials folder " + o_.credentials);
    }
    const std::string uri = std::string("file://") + abs + "/";
    auto& props = qos.properties().properties();
    props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri + "identity_ca.pem");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri + "certificate.pem");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri + "private_key.pem");
    props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                       uri + "identity_ca.pem");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance",
                       uri + "governance.p7s");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                       uri + "permissions.p7s");
    props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  }

  void open() {
    fd::Log::SetVerbosity(fd::Log::Kind::Error);
    auto* factory = fd::DomainParticipantFactory::get_instance();
    fd::DomainParticipantQos qos = fd::PARTICIPANT_QOS_DEFAULT;
    if (!o_.profile.empty()) {
      if (factory->load_XML_profiles_file(o_.profile) != ReturnCode_t::RETCODE_OK ||
          factory->get_participant_qos_from_profile("fdisim_participant", qos) !=
              ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("cannot load DDS profile " + o_.profile);
      }
    }
    if (!o_.credentials.empty()) add_security(qos);
    participant_ = factory->create_participant(o_.domain, qos);
    if (participant_ == nullptr) throw std::runtime_error("cannot create the participant");

    const std::string partition = "fdisim-" + std::to_string(o_.token);
    fd::PublisherQos pq = fd::PUBLISHER_QOS_DEFAULT;
    pq.partition().push_back(partition.c_str());
    fd::SubscriberQos sq = fd::SUBSCRIBER_QOS_DEFAULT;
    sq.partition().push_back(partition.c_str());
    fd::Publisher* pub = participant_->create_publisher(pq);
    fd::Subscriber* sub = participant_->create_subscriber(sq);

    fd::Topic* report = topic("rt/fdisim/report", new ctl::ReportPubSubType());
    fd::Topic* grant = topic("rt/fdisim/grant", new ctl::GrantPubSubType());
    fd::Topic* readings = topic("rt/fdisim/sensor_readings", new msg::SensorReadingsPubSubType());
    fd::Topic* diagnosis = topic("rt/fdisim/diagnosis/" + o_.name, new msg::DiagnosisPubSubType());

    fd::DataWriterQos rq = fd::DATAWRITER_QOS_DEFAULT;  // reports
    data_qos(rq);
    rq.liveliness().kind = fd::AUTOMATIC_LIVELINESS_QOS;
    rq.liveliness().lease_duration = Duration_t(0, 800'000'000);
    rq.liveliness().announcement_period = Duration_t(0, 200'000'000);
    report_writer_ = pub->create_datawriter(report, rq);

    fd::DataReaderQos gq = fd::DATAREADER_QOS_DEFAULT;  // grants
    gq.reliability().kind = fd::RELIABLE_RELIABILITY_QOS;
    gq.durability().kind = fd::TRANSIENT_LOCAL_DURABILITY_QOS;
    gq.history().kind = fd::KEEP_LAST_HISTORY_QOS;
    gq.history().depth = 1;
    grant_reader_ = sub->create_datareader(grant, gq, &grant_listener_);

    fd::DataReaderQos dq = fd::DATAREADER_QOS_DEFAULT;
    data_qos(dq);
    readings_reader_ = sub->create_datareader(readings, dq, &readings_listener_);
    fd::DataWriterQos wq = fd::DATAWRITER_QOS_DEFAULT;
    data_qos(wq);
    wq.reliability().max_blocking_time = Duration_t(10, 0);
    diagnosis_writer_ = pub->create_datawriter(diagnosis, wq);
    if (!report_writer_ || !grant_reader_ || !readings_reader_ || !diagnosis_writer_) {
      throw std::runtime_error("cannot create the DDS endpoints");
    }

    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    report_.token(o_.token);
    report_.protocol(ctl::PROTOCOL_VERSION);
    report_.member(o_.name);
    report_.pid(static_cast<long long>(::getpid()));
    report_.host(std::string(host));
    report_.host_id(host_id());
    scheme_.alpha =
        o_.divider / o_.base_rate_hz / (o_.time_constant_s + o_.divider / o_.base_rate_hz);
    scheme_.threshold = o_.threshold_radps;
    scheme_.confirm = o_.confirm_steps;
  }

  fd::Topic* topic(const std::string& name, fd::TopicDataType* type) {
    fd::TypeSupport support(type);
    support.register_type(participant_);
    return participant_->create_topic(name, support.get_type_name(), fd::TOPIC_QOS_DEFAULT);
  }

  bool matched() const {
    fd::PublicationMatchedStatus report, diagnosis;
    fd::SubscriptionMatchedStatus grant, readings;
    report_writer_->get_publication_matched_status(report);
    diagnosis_writer_->get_publication_matched_status(diagnosis);
    grant_reader_->get_subscription_matched_status(grant);
    readings_reader_->get_subscription_matched_status(readings);
    // diagnosis/<name>: the recorder reads it; sensor_readings: the sensors write it.
    return report.current_count >= 1 && grant.current_count >= 1 && readings.current_count >= 1 &&
           diagnosis.current_count >= 1;
  }

  void send(std::uint8_t kind, const std::string& detail = "") {
    report_.kind(kind);
    report_.completed_step(completed_);
    report_.steps() = batch_;
    report_.detail(detail);
    batch_.clear();
    if (!report_writer_->write(&report_)) throw std::runtime_error("report write failed");
  }

  // PROTOCOL.md "Joining": match, learn the run id from the announcement, READY until granted.
  bool join() {
    const auto deadline =
        Clock::now() + std::chrono::milliseconds(static_cast<long long>(o_.join_timeout_s * 1000));
    // matched() asks the readers for their status: never under in_.mutex, which our listeners
    // take while Fast DDS holds their reader's own mutex (a lock-order deadlock otherwise).
    for (;;) {
      const bool peers = matched();
      std::unique_lock<std::mutex> lock(in_.mutex);
      if (in_.announced && peers) break;
      if (Clock::now() > deadline) return fail_join("no coordinator or peers");
      in_.cv.wait_for(lock, std::chrono::milliseconds(20));
    }
    std::unique_lock<std::mutex> lock(in_.mutex);
    report_.run_id(in_.run_id);
    // Samples of another run that slipped in before the run id was known.
    for (auto it = in_.readings.begin(); it != in_.readings.end();) {
      it = it->second.header().run_id() == in_.run_id ? std::next(it) : in_.readings.erase(it);
    }
    while (in_.granted < 0 && in_.state == ctl::GRANT_RUN) {
      lock.unlock();
      send(ctl::REPORT_READY);
      lock.lock();
      in_.cv.wait_for(lock, std::chrono::milliseconds(200));
      if (Clock::now() > deadline) return fail_join("no grant");
    }
    if (in_.state != ctl::GRANT_RUN) return fail_join("the run ended: " + in_.reason);
    return true;
  }

  bool fail_join(const std::string& why) {
    std::fprintf(stderr, "%s: cannot join (domain %d, partition fdisim-%llu): %s\n",
                 o_.name.c_str(), o_.domain, o_.token, why.c_str());
    return false;
  }

  int step_loop() {
    const long long last = o_.last_step;
    long long granted = -1;
    msg::Diagnosis out;
    for (long long k = 0; k <= last; k += o_.divider) {
      const long long s = k - k % o_.sensors_divider;  // same-step input (PROTOCOL.md "Inputs")
      msg::SensorReadings readings;
      {
        std::unique_lock<std::mutex> lock(in_.mutex);
        for (;;) {
          granted = in_.granted;
          if (in_.state != ctl::GRANT_RUN) {
            std::fprintf(stderr, "%s: run stopped after step %lld: %s\n", o_.name.c_str(),
                         completed_, in_.reason.c_str());
            return in_.state == ctl::GRANT_END ? 0 : 1;
          }
          if (granted >= k && in_.readings.count(s)) break;
          if (in_.cv.wait_for(lock, std::chrono::milliseconds(100)) == std::cv_status::timeout) {
            lock.unlock();  // keep-alive: the coordinator ends a run whose member is silent
            send(batch_.empty() ? ctl::REPORT_WAITING : ctl::REPORT_PROGRESS,
                 "waiting for step " + std::to_string(k));
            lock.lock();
          }
        }
        readings = in_.readings.at(s);
        in_.readings.erase(in_.readings.begin(),
                           in_.readings.lower_bound(s));  // never needed again
      }
      scheme_.step(readings, out);
      out.header().run_id(report_.run_id());
      out.header().step(static_cast<unsigned long long>(k));
      if (!diagnosis_writer_->write(&out)) throw std::runtime_error("diagnosis write failed");
      ctl::StepEntry e;
      e.step(k);
      e.digest(external::step_digest(external::sample_digest(out)));
      batch_.push_back(e);
      completed_ = std::min(k + o_.divider - 1, last);
      if (batch_.size() >= 32 || completed_ == last || k + o_.divider > granted)
        send(ctl::REPORT_PROGRESS);
    }
    send(ctl::REPORT_FINISHED);
    diagnosis_writer_->wait_for_acknowledgments(Duration_t(5, 0));
    report_writer_->wait_for_acknowledgments(Duration_t(5, 0));
    std::unique_lock<std::mutex> lock(in_.mutex);  // stay until the coordinator ends the run
    in_.cv.wait_for(lock, std::chrono::seconds(5), [&] { return in_.state != ctl::GRANT_RUN; });
    std::printf("%s: finished step %lld (%s)\n", o_.name.c_str(), completed_, in_.reason.c_str());
    return in_.state == ctl::GRANT_ABORT ? 1 : 0;
  }

  Options o_;
  Inbox in_;
  GrantListener grant_listener_;
  ReadingsListener readings_listener_;
  fd::DomainParticipant* participant_ = nullptr;
  fd::DataWriter* report_writer_ = nullptr;
  fd::DataReader* grant_reader_ = nullptr;
  fd::DataReader* readings_reader_ = nullptr;
  fd::DataWriter* diagnosis_writer_ = nullptr;
  ctl::Report report_;
  std::vector<ctl::StepEntry> batch_;
  Scheme scheme_;
  long long completed_ = -1;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    Member member(o);
    return member.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "external_diagnoser: %s\n", e.what());
    return 2;
  }
}
