// SPDX-License-Identifier: MIT
// Launched runs with --secure are authenticated and access-controlled (issue 24, docs/SECURITY.md):
// a participant without the run's credentials, even root's, can neither join, publish nor read;
// a member's credentials let it publish its own topics only.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <nlohmann/json.hpp>

#include "components/block_params.h"
#include "components/topics.h"
#include "config/scenario.h"
#include "dds/participant.h"
#include "fdisim_msgsPubSubTypes.h"
#include "fdisim_run_controlPubSubTypes.h"
#include "process_fixture.h"

using namespace fdisim;
using namespace fdisim::testing;
namespace fd = eprosima::fastdds::dds;
namespace fdds = fdisim::dds;

namespace {

const std::string kShort = source_path("tests/dds/short-straight-and-level.yaml");

nlohmann::json summary_of(const std::string& run_dir) {
  std::ifstream in(run_dir + "/summary.json");
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

// A participant on the run's domain and partition, with `credentials` ("" none).
struct Intruder {
  fd::DomainParticipant* participant = nullptr;
  fd::Publisher* pub = nullptr;
  fd::Subscriber* sub = nullptr;
  fdds::RunChannel run;

  Intruder(int domain, const std::string& credentials) {
    run.domain = domain;
    run.token = static_cast<std::uint64_t>(domain);
    run.credentials = credentials;
    participant = fdds::make_participant(run, "intruder");
    fd::PublisherQos pq = fd::PUBLISHER_QOS_DEFAULT;
    pq.partition().push_back(fdds::partition_of(run).c_str());
    pub = participant->create_publisher(pq);
    fd::SubscriberQos sq = fd::SUBSCRIBER_QOS_DEFAULT;
    sq.partition().push_back(fdds::partition_of(run).c_str());
    sub = participant->create_subscriber(sq);
  }
  ~Intruder() { fdds::delete_participant(participant); }

  template <class PubSubType>
  fd::Topic* topic(const std::string& name) {
    fd::TypeSupport type(new PubSubType());
    type.register_type(participant);
    return participant->create_topic(name, type.get_type_name(), fd::TOPIC_QOS_DEFAULT);
  }
};

int matched(fd::DataWriter* w) {
  fd::PublicationMatchedStatus m;
  w->get_publication_matched_status(m);
  return m.current_count;
}
int matched(fd::DataReader* r) {
  fd::SubscriptionMatchedStatus m;
  r->get_subscription_matched_status(m);
  return m.current_count;
}

}  // namespace

TEST_CASE("a participant without the run's credentials can neither join, forge nor read a run") {
  const std::string dir = scratch_dir("security-intruder");
  const int domain = claim_test_domain();
  const std::string expected = [&] {
    Process run({fdisim_exe(), "run", kShort, "--out", dir + "/inproc", "-q"}, dir + "/run.log");
    REQUIRE(run.wait(60) == 0);
    return summary_of(dir + "/inproc")["fingerprint"].get<std::string>();
  }();
  // Paced at 2x real time: about 10 s of run for the intruder to try everything in.
  Process launch({fdisim_exe(), "launch", kShort, "--out", dir + "/out", "--domain",
                  std::to_string(domain), "--speed", "2", "--secure"},
                 dir + "/launch.log");
  REQUIRE(wait_for_log(launch, "coordinator: sensors ready", 60));
  {
    // As whoever runs the test (root in CI): one participant forges, another spies on a topic
    // the first does not write, so that they cannot see each other's endpoints.
    Intruder in(domain, "");
    Intruder spy_participant(domain, "");
    REQUIRE(in.participant != nullptr);
    REQUIRE(spy_participant.participant != nullptr);
    fd::DataWriter* report = in.pub->create_datawriter(
        in.topic<ctl::ReportPubSubType>(fdds::kReportTopic), fdds::report_writer_qos());
    fd::DataWriter* grant = in.pub->create_datawriter(
        in.topic<ctl::GrantPubSubType>(fdds::kGrantTopic), fdds::grant_writer_qos());
    fd::DataWriter* state = in.pub->create_datawriter(
        in.topic<msg::AircraftStatePubSubType>(fdds::wire_topic(topics::kAircraftState)),
        fdds::data_writer_qos(64));
    fd::DataReader* spy =
        spy_participant.sub->create_datareader(spy_participant.topic<msg::SensorReadingsPubSubType>(
                                                   fdds::wire_topic(topics::kSensorReadings)),
                                               fdds::data_reader_qos(64));
    REQUIRE(report != nullptr);
    REQUIRE(grant != nullptr);
    REQUIRE(state != nullptr);
    REQUIRE(spy != nullptr);
    // What succeeded against an insecure run (issue 24): a FINISHED in the plant's name, an END
    // grant, an aircraft state ahead of the plant. Here none of them may reach anyone.
    const std::uint64_t run_id = setup::run_id_for(config::load_scenario(kShort));
    ctl::Report r;
    r.run_id(run_id);
    r.token(in.run.token);
    r.member("plant");
    r.kind(ctl::REPORT_FINISHED);
    r.completed_step(4000);
    ctl::Grant g;
    g.run_id(run_id);
    g.token(in.run.token);
    g.state(ctl::GRANT_END);
    msg::AircraftState s;
    s.header().run_id(run_id);
    s.header().step(1'000'000);
    s.position_N_m()[2] = -5000.0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(4);
    while (std::chrono::steady_clock::now() < until) {
      report->write(&r);
      grant->write(&g);
      state->write(&s);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    CHECK(matched(report) == 0);
    CHECK(matched(grant) == 0);
    CHECK(matched(state) == 0);
    CHECK(matched(spy) == 0);
    msg::SensorReadings seen;
    fd::SampleInfo info;
    CHECK(spy->take_next_sample(&seen, &info) != ReturnCode_t::RETCODE_OK);
  }
  INFO(launch.log());
  REQUIRE(launch.wait(90) == 0);
  const nlohmann::json s = summary_of(dir + "/out");
  CHECK(s["verdict"] == "ok");
  CHECK(s["fingerprint"] == expected);
  // The identities died with the run.
  CHECK_FALSE(std::filesystem::exists(dir + "/out/credentials"));
  CHECK_FALSE(std::filesystem::exists(launch_credentials(launch, dir + "/out", "plant")));
}

TEST_CASE("a member's credentials are private and let it publish its own topics only") {
  const std::string dir = scratch_dir("security-member");
  const int domain = claim_test_domain();
  Process launch({fdisim_exe(), "launch", kShort, "--out", dir + "/out", "--domain",
                  std::to_string(domain), "--speed", "2", "--secure"},
                 dir + "/launch.log");
  REQUIRE(wait_for_log(launch, "coordinator: sensors ready", 60));
  const std::string sensors = launch_credentials(launch, dir + "/out", "sensors");
  struct stat st {};
  REQUIRE(::stat(sensors.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0700);
  REQUIRE(::stat((sensors + "/private_key.pem").c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0600);
  REQUIRE(::stat((sensors + "/..").c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0700);
  {
    Intruder in(domain, sensors);
    REQUIRE(in.participant != nullptr);
    // Its own: a report (every member's) and the sensor readings; its input: the state.
    CHECK(in.pub->create_datawriter(in.topic<ctl::ReportPubSubType>(fdds::kReportTopic),
                                    fdds::report_writer_qos()) != nullptr);
    fd::Topic* state =
        in.topic<msg::AircraftStatePubSubType>(fdds::wire_topic(topics::kAircraftState));
    CHECK(in.sub->create_datareader(state, fdds::data_reader_qos(64)) != nullptr);
    // Another member's topic, or the coordinator's: refused by the access control.
    CHECK(in.pub->create_datawriter(state, fdds::data_writer_qos(64)) == nullptr);
    CHECK(in.pub->create_datawriter(in.topic<ctl::GrantPubSubType>(fdds::kGrantTopic),
                                    fdds::grant_writer_qos()) == nullptr);
    CHECK(in.pub->create_datawriter(in.topic<msg::ActuatorCommandsPubSubType>(
                                        fdds::wire_topic(topics::kActuatorCommands)),
                                    fdds::data_writer_qos(64)) == nullptr);
  }
  INFO(launch.log());
  CHECK(launch.wait(90) == 0);
}
