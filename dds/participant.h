// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace fdisim::dds {

/// Which transports a participant uses. All the built-in choices stay on this host.
enum class Transport {
  localhost,  ///< shared memory (data-sharing where possible) + UDP bound to 127.0.0.1: default
  shm,        ///< shared memory only
  udp,        ///< UDP on 127.0.0.1 only, no shared memory, no data-sharing
  profile,    ///< the XML profile "fdisim_participant" from FASTRTPS_DEFAULT_PROFILES_FILE
  lab,        ///< UDP on RunChannel::address (and 127.0.0.1): several hosts (docs/DEPLOYMENT.md)
};

Transport parse_transport(const std::string& text);  ///< throws std::invalid_argument
const char* to_string(Transport transport);

/// What every endpoint of one run shares.
struct RunChannel {
  int domain = 0;           ///< 0..232 (Fast DDS exits above 232)
  std::uint64_t token = 0;  ///< run token: the partition "fdisim-<token>"
  Transport transport = Transport::localhost;
  /// Transport::lab: this host's IPv4 address on the lab network (the only interface used
  /// besides 127.0.0.1).
  std::string address;
  /// Transport::lab: "ADDRESS:PORT" of a Fast DDS discovery server (`fastdds discovery -i 0`);
  /// empty: multicast discovery on the lab network.
  std::string discovery_server;
  /// This participant's credentials folder (dds/security/credentials.h), made by the launch;
  /// empty: no DDS-Security (a launch without `--secure`).
  std::string credentials;
};

/// Highest usable domain id (port 7400 + 250 * domain must fit).
inline constexpr int kMaxDomain = 232;

/// Creates a participant (Fast DDS log tamed to errors), authenticated and access-controlled
/// when the run has credentials. Throws std::runtime_error.
eprosima::fastdds::dds::DomainParticipant* make_participant(const RunChannel& run,
                                                            const std::string& name);
/// Deletes every entity of the participant, then the participant (null is fine).
void delete_participant(eprosima::fastdds::dds::DomainParticipant* participant);

/// The partition name of the run.
std::string partition_of(const RunChannel& run);

/// Data topics: RELIABLE, KEEP_ALL bounded at `depth` samples, VOLATILE (the start-up
/// handshake makes sure every reader matched before step 0).
eprosima::fastdds::dds::DataWriterQos data_writer_qos(int depth);
eprosima::fastdds::dds::DataReaderQos data_reader_qos(int depth);
/// Reports: RELIABLE, KEEP_ALL, AUTOMATIC liveliness with a short lease (crash detection).
eprosima::fastdds::dds::DataWriterQos report_writer_qos();
eprosima::fastdds::dds::DataReaderQos report_reader_qos();
/// Grants: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 (grants are cumulative; a late joiner
/// gets the latest).
eprosima::fastdds::dds::DataWriterQos grant_writer_qos();
eprosima::fastdds::dds::DataReaderQos grant_reader_qos();

/// `fdisim ctl` commands: RELIABLE, VOLATILE, KEEP_ALL (a command is sent only once the
/// ctl's writer matched the coordinator's reader).
eprosima::fastdds::dds::DataWriterQos ctl_writer_qos();
eprosima::fastdds::dds::DataReaderQos ctl_reader_qos();
/// Their answers: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 64. The ctl cannot know whether the
/// coordinator's answer writer has matched its reader yet (it sees only its own side), so the
/// coordinator keeps its recent answers for a reader that matches late; the ctl picks its own
/// by request id.
eprosima::fastdds::dds::DataWriterQos ctl_ack_writer_qos();
eprosima::fastdds::dds::DataReaderQos ctl_ack_reader_qos();

/// Liveliness lease of a member's report writer [ms].
inline constexpr int kLivelinessLeaseMs = 800;

// Topic names on the bus: ROS 2 style ("rt/" + a ROS name), valid in the DDS 1.4 topic-name
// grammar (letters, digits, '_', '/'): Cyclone DDS refuses a '.' (issue 25).
inline constexpr const char* kReportTopic = "rt/fdisim/report";
inline constexpr const char* kGrantTopic = "rt/fdisim/grant";
inline constexpr const char* kScenarioTopic = "rt/fdisim/scenario";
inline constexpr const char* kCtlCommandTopic = "rt/fdisim/ctl";
inline constexpr const char* kCtlAckTopic = "rt/fdisim/ctl_ack";
/// The DDS topic of a dataflow topic (components/topics.h): "rt/fdisim/" + its name.
std::string wire_topic(const std::string& dataflow_topic);

}  // namespace fdisim::dds
