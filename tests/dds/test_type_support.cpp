// SPDX-License-Identifier: MIT
// A payload a member cannot decode is refused, never thrown out of the middleware's thread
// (tests/fuzz/fuzz_sample found a bad encapsulation byte ending a member in std::terminate).
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

#include "dds/type_support.h"
#include "fdisim_run_control.h"
#include "fdisim_run_controlPubSubTypes.h"

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

template <class Type, class T>
bool deserialize_bytes(const std::vector<std::uint8_t>& bytes, T& out) {
  Type type;
  SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, &out);
}

template <class T>
void refuses_undecodable() {
  using Type = typename fdisim::dds::TopicTypeSupport<T>::PubSubType;
  T sample;
  // The input the fuzzer kept (a SensorReadings payload, its first octet 0x15): an
  // encapsulation Fast CDR does not know.
  std::vector<std::uint8_t> bad(160, 0);
  bad[0] = 0x15;
  bad[2] = 0x01;
  CHECK_FALSE(deserialize_bytes<Type>(bad, sample));
  // Too short for the sample.
  CHECK_FALSE(deserialize_bytes<Type>({0x00, 0x01, 0x00, 0x00, 0x07}, sample));
  // A sound sample still reads.
  T sent;
  sent.header().step(42);
  Type type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&sent)());
  REQUIRE(type.serialize(&sent, &payload));
  std::vector<std::uint8_t> good(payload.data, payload.data + payload.length);
  REQUIRE(deserialize_bytes<Type>(good, sample));
  CHECK(sample.header().step() == 42);
}

}  // namespace

TEST_CASE("every topic type refuses a payload it cannot decode instead of throwing") {
  refuses_undecodable<fdisim::msg::AircraftState>();
  refuses_undecodable<fdisim::msg::SurfaceDeflections>();
  refuses_undecodable<fdisim::msg::ActuatorCommands>();
  refuses_undecodable<fdisim::msg::SensorReadings>();
  refuses_undecodable<fdisim::msg::FaultTruth>();
  refuses_undecodable<fdisim::msg::RedundantSensorReadings>();
  refuses_undecodable<fdisim::msg::SensorFaultTruth>();
  refuses_undecodable<fdisim::msg::FaultEvents>();
  refuses_undecodable<fdisim::msg::Wind>();
  refuses_undecodable<fdisim::msg::Diagnosis>();
  refuses_undecodable<fdisim::msg::Excitation>();
}

TEST_CASE("the run control's report and grant refuse an undecodable payload") {
  fdisim::dds::CheckedPubSubType<fdisim::ctl::ReportPubSubType> report_type;
  fdisim::ctl::Report report;
  std::vector<std::uint8_t> bad(64, 0);
  bad[0] = 0x15;
  SerializedPayload_t payload(static_cast<std::uint32_t>(bad.size()));
  std::memcpy(payload.data, bad.data(), bad.size());
  payload.length = static_cast<std::uint32_t>(bad.size());
  CHECK_FALSE(report_type.deserialize(&payload, &report));
}
