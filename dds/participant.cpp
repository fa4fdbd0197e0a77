// SPDX-License-Identifier: MIT
#include "dds/participant.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>

#include "dds/launch/domain_claim.h"
#include "dds/launch/shm_cleanup.h"

namespace fdisim::dds {

namespace fd = eprosima::fastdds::dds;
using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
using eprosima::fastrtps::Duration_t;

Transport parse_transport(const std::string& text) {
  if (text == "localhost") return Transport::localhost;
  if (text == "shm") return Transport::shm;
  if (text == "udp") return Transport::udp;
  if (text == "profile") return Transport::profile;
  if (text == "lab") return Transport::lab;
  throw std::invalid_argument("transport '" + text +
                              "': expected localhost, shm, udp, lab or profile");
}

const char* to_string(Transport t) {
  switch (t) {
    case Transport::localhost:
      return "localhost";
    case Transport::shm:
      return "shm";
    case Transport::udp:
      return "udp";
    case Transport::profile:
      return "profile";
    case Transport::lab:
      return "lab";
  }
  return "?";
}

std::string wire_topic(const std::string& dataflow_topic) { return "rt/fdisim/" + dataflow_topic; }

std::string partition_of(const RunChannel& run) { return "fdisim-" + std::to_string(run.token); }

namespace {

/// Transport::lab: UDPv4 on the lab address and on 127.0.0.1. Loopback too, because Fast DDS
/// rewrites a peer's locator on one of this host's own addresses to 127.0.0.1 (a discovery
/// server hands members on its own host out that way): without a loopback socket those
/// members never hear each other (issue 25). Loopback never leaves the host.
fd::DomainParticipantQos lab_qos(const RunChannel& run, const std::string& name) {
  using namespace eprosima::fastrtps::rtps;
  if (run.address.empty()) {
    throw std::runtime_error(
        "transport lab needs this host's address (--address or FDISIM_ADDRESS)");
  }
  fd::DomainParticipantQos qos;
  qos.name("fdisim." + name);
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back(run.address);
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  qos.transport().user_transports.push_back(udp);
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  // A remote member's crash is seen when this lease expires (the coordinator cannot check its
  // pid): 3 s, under the 5 s stall timeout, announced every 0.5 s (6 chances per lease).
  discovery.leaseDuration = Duration_t(3, 0);
  discovery.leaseDuration_announcementperiod = Duration_t(0, 500'000'000);
  if (!run.discovery_server.empty()) {
    const auto colon = run.discovery_server.rfind(':');
    const std::string host = run.discovery_server.substr(0, colon);
    const int port =
        colon == std::string::npos ? 11811 : std::stoi(run.discovery_server.substr(colon + 1));
    RemoteServerAttributes server;
    server.ReadguidPrefix("44.53.00.5f.45.50.52.4f.53.49.4d.41");  // `fastdds discovery -i 0`
    Locator_t locator;
    IPLocator::setIPv4(locator, host);
    locator.port = static_cast<std::uint32_t>(port);
    server.metatrafficUnicastLocatorList.push_back(locator);
    discovery.discoveryProtocol = DiscoveryProtocol_t::CLIENT;
    discovery.m_DiscoveryServers.push_back(server);
  }
  return qos;
}

}  // namespace

fd::DomainParticipant* make_participant(const RunChannel& run, const std::string& name) {
  fd::Log::SetVerbosity(fd::Log::Kind::Error);
  if (run.domain < 0 || run.domain > kMaxDomain) {
    throw std::runtime_error("domain " + std::to_string(run.domain) + " outside 0.." +
                             std::to_string(kMaxDomain));
  }
  // A shared-memory port left by a SIGKILLed participant of this domain poisons the next
  // participant that gets its id: nobody can reach it, and the run never joins. Only files that
  // no live process uses are removed, so a running peer is never touched.
  // The sweep and the creation of this participant's own ports are one step under the
  // domain's ports lock, so that no other member's sweep runs between them.
  const launch::DomainPortsLock ports_lock(run.domain);
  if (run.transport != Transport::udp && run.transport != Transport::lab) {
    launch::remove_stale_domain_ports(run.domain);
  }
  auto* factory = fd::DomainParticipantFactory::get_instance();
  fd::DomainParticipant* p = nullptr;
  if (run.transport == Transport::profile) {
    // FASTRTPS_DEFAULT_PROFILES_FILE is read by the factory; deploy/dds/*.xml name the profile.
    p = factory->create_participant_with_profile(static_cast<fd::DomainId_t>(run.domain),
                                                 "fdisim_participant");
  } else if (run.transport == Transport::lab) {
    p = factory->create_participant(static_cast<fd::DomainId_t>(run.domain), lab_qos(run, name));
  } else {
    // Mirrors deploy/dds/localhost.xml (and its shm-only / udp-only variants).
    fd::DomainParticipantQos qos;
    qos.name("fdisim." + name);
    qos.transport().use_builtin_transports = false;
    if (run.transport != Transport::udp) {
      auto shm = std::make_shared<SharedMemTransportDescriptor>();
      shm->segment_size(2 * 1024 * 1024);
      qos.transport().user_transports.push_back(shm);
    }
    if (run.transport != Transport::shm) {
      auto udp = std::make_shared<UDPv4TransportDescriptor>();
      udp->interfaceWhiteList.emplace_back("127.0.0.1");  // never leave the host
      qos.transport().user_transports.push_back(udp);
    }
    // A dead participant is forgotten after a few seconds (crashes are detected faster,
    // by the liveliness of the report writer).
    qos.wire_protocol().builtin.discovery_config.leaseDuration = Duration_t(4, 0);
    qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
        Duration_t(1, 0);
    p = factory->create_participant(static_cast<fd::DomainId_t>(run.domain), qos);
  }
  if (p == nullptr) throw std::runtime_error("cannot create the DDS participant for " + name);
  return p;
}

void delete_participant(fd::DomainParticipant* participant) {
  if (participant == nullptr) return;
  participant->delete_contained_entities();
  fd::DomainParticipantFactory::get_instance()->delete_participant(participant);
}

namespace {

template <class Qos>
void reliable_keep_all(Qos& qos, int depth) {
  qos.reliability().kind = fd::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = fd::KEEP_ALL_HISTORY_QOS;
  qos.resource_limits().max_samples = depth;
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = depth;
  // Grow on demand up to the limit: preallocating 4096 reports (8 KiB each) cost 35 MB.
  qos.resource_limits().allocated_samples = std::min(depth, 64);
  qos.durability().kind = fd::VOLATILE_DURABILITY_QOS;
}

/// RELIABLE, TRANSIENT_LOCAL, KEEP_LAST `depth`: the latest samples for a late joiner.
template <class Qos>
void reliable_durable_last(Qos& qos, int depth) {
  qos.reliability().kind = fd::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = fd::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  qos.durability().kind = fd::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.data_sharing().off();
}

/// Faster repair of a lost UDP datagram than the default 3 s heartbeat.
void fast_heartbeat(fd::DataWriterQos& qos) {
  qos.reliable_writer_qos().times.heartbeatPeriod = Duration_t(0, 100'000'000);
}

}  // namespace

fd::DataWriterQos data_writer_qos(int depth) {
  fd::DataWriterQos qos = fd::DATAWRITER_QOS_DEFAULT;
  reliable_keep_all(qos, depth);
  qos.reliability().max_blocking_time = Duration_t(10, 0);
  qos.publish_mode().kind = fd::SYNCHRONOUS_PUBLISH_MODE;
  // No data sharing, whatever the transport: measured on this host (bench --modes, idle, 3
  // runs), the default scenario launched at 24.5x real time with it and 32.3x without (CPU per
  // step 371 -> 264 us, the recorder 162 -> 91 us); the shared-memory transport still carries
  // the samples between processes of one host.
  qos.data_sharing().off();
  fast_heartbeat(qos);
  return qos;
}

fd::DataReaderQos data_reader_qos(int depth) {
  fd::DataReaderQos qos = fd::DATAREADER_QOS_DEFAULT;
  reliable_keep_all(qos, depth);
  qos.data_sharing().off();  // see data_writer_qos
  return qos;
}

fd::DataWriterQos report_writer_qos() {
  fd::DataWriterQos qos = fd::DATAWRITER_QOS_DEFAULT;
  reliable_keep_all(qos, 256);
  qos.reliability().max_blocking_time = Duration_t(10, 0);
  qos.data_sharing().off();  // bounded strings and sequences: not a plain type anyway
  qos.liveliness().kind = fd::AUTOMATIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = Duration_t(0, kLivelinessLeaseMs * 1'000'000u);
  qos.liveliness().announcement_period = Duration_t(0, kLivelinessLeaseMs / 4 * 1'000'000u);
  fast_heartbeat(qos);
  return qos;
}

fd::DataReaderQos report_reader_qos() {
  fd::DataReaderQos qos = fd::DATAREADER_QOS_DEFAULT;
  reliable_keep_all(qos, 4096);
  qos.data_sharing().off();
  qos.liveliness().kind = fd::AUTOMATIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = Duration_t(0, kLivelinessLeaseMs * 1'000'000u);
  return qos;
}

fd::DataWriterQos grant_writer_qos() {
  fd::DataWriterQos qos = fd::DATAWRITER_QOS_DEFAULT;
  reliable_durable_last(qos, 1);
  fast_heartbeat(qos);
  return qos;
}

fd::DataReaderQos grant_reader_qos() {
  fd::DataReaderQos qos = fd::DATAREADER_QOS_DEFAULT;
  reliable_durable_last(qos, 1);
  return qos;
}

fd::DataWriterQos ctl_writer_qos() {
  fd::DataWriterQos qos = fd::DATAWRITER_QOS_DEFAULT;
  reliable_keep_all(qos, 64);
  qos.data_sharing().off();
  fast_heartbeat(qos);
  return qos;
}

fd::DataWriterQos ctl_ack_writer_qos() {
  fd::DataWriterQos qos = fd::DATAWRITER_QOS_DEFAULT;
  reliable_durable_last(qos, 64);
  fast_heartbeat(qos);
  return qos;
}

fd::DataReaderQos ctl_ack_reader_qos() {
  fd::DataReaderQos qos = fd::DATAREADER_QOS_DEFAULT;
  reliable_durable_last(qos, 64);
  return qos;
}

fd::DataReaderQos ctl_reader_qos() {
  fd::DataReaderQos qos = fd::DATAREADER_QOS_DEFAULT;
  reliable_keep_all(qos, 64);
  qos.data_sharing().off();
  return qos;
}

}  // namespace fdisim::dds
