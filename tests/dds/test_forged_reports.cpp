// SPDX-License-Identifier: MIT
// A participant that is not a member publishes reports in a member's name (issue 24, forgery):
// what no honest member can report ends the run, failed, instead of a forged success. These are
// the coordinator's own checks; a launch with --secure keeps a forger from reaching it at all
// (tests/dds/test_security.cpp).
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "components/block_params.h"
#include "config/scenario.h"
#include "dds/participant.h"
#include "fdisim_run_controlPubSubTypes.h"
#include "process_fixture.h"

using namespace fdisim;
using namespace fdisim::testing;
namespace fd = eprosima::fastdds::dds;

namespace {

const std::string kLong = source_path("deploy/scenarios/straight-and-level.yaml");

// Publishes `forged` on the report topic of domain/token `domain` once the coordinator's
// reader matched.
void forge(int domain, ctl::Report forged, std::uint16_t protocol = ctl::PROTOCOL_VERSION) {
  fdisim::dds::RunChannel run;
  run.domain = domain;
  run.token = static_cast<std::uint64_t>(domain);
  fd::DomainParticipant* participant = fdisim::dds::make_participant(run, "forger");
  REQUIRE(participant != nullptr);
  fd::PublisherQos pq = fd::PUBLISHER_QOS_DEFAULT;
  pq.partition().push_back(fdisim::dds::partition_of(run).c_str());
  fd::Publisher* pub = participant->create_publisher(pq);
  fd::TypeSupport type(new ctl::ReportPubSubType());
  type.register_type(participant);
  fd::Topic* topic = participant->create_topic(fdisim::dds::kReportTopic, type.get_type_name(),
                                               fd::TOPIC_QOS_DEFAULT);
  fd::DataWriter* writer = pub->create_datawriter(topic, fdisim::dds::report_writer_qos());
  REQUIRE(writer != nullptr);
  for (int i = 0; i < 500; ++i) {
    fd::PublicationMatchedStatus m;
    writer->get_publication_matched_status(m);
    if (m.current_count > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  forged.run_id(setup::run_id_for(config::load_scenario(kLong)));
  forged.token(run.token);
  forged.protocol(protocol);
  CHECK(writer->write(&forged));
  writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  fdisim::dds::delete_participant(participant);
}

}  // namespace

TEST_CASE("a forged FINISHED report in a member's name fails the run, it does not end it ok") {
  const std::string dir = scratch_dir("forged-finished");
  const int domain = claim_test_domain();
  Process launch(
      {fdisim_exe(), "launch", kLong, "--out", dir + "/out", "--domain", std::to_string(domain)},
      dir + "/log");
  for (const char* member : {"autopilot", "plant", "recorder", "sensors"}) {
    REQUIRE(wait_for_log(launch, std::string(member) + " ready", 30));
  }
  ctl::Report r;
  r.member("plant");
  r.kind(ctl::REPORT_FINISHED);
  r.pid(1);
  r.host("forger");
  r.completed_step(60000);  // the last step, long before the run got there
  forge(domain, r);
  const int code = launch.wait(20);
  INFO(launch.log());
  CHECK(code == 1);
  CHECK(launch.log().find("component 'plant': reported step 60000, beyond its grant") !=
        std::string::npos);
}

TEST_CASE("a report in another protocol version ends the run naming its member") {
  const std::string dir = scratch_dir("forged-protocol");
  const int domain = claim_test_domain();
  Process launch({fdisim_exe(), "launch", kLong, "--out", dir + "/out", "--domain",
                  std::to_string(domain), "--external", "recorder"},
                 dir + "/log");
  REQUIRE(wait_for_log(launch, "recorder is external", 30));
  ctl::Report r;
  r.member("recorder");
  r.kind(ctl::REPORT_READY);
  r.pid(1);
  r.completed_step(-1);
  forge(domain, r, ctl::PROTOCOL_VERSION + 1);
  const int code = launch.wait(30);
  INFO(launch.log());
  CHECK(code == 1);
  CHECK(launch.log().find("component 'recorder' speaks fdisim protocol " +
                          std::to_string(ctl::PROTOCOL_VERSION + 1) + ", this run speaks " +
                          std::to_string(ctl::PROTOCOL_VERSION)) != std::string::npos);
}
