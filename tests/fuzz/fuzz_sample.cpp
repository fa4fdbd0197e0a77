// SPDX-License-Identifier: MIT
// libFuzzer target: a member's sample intake. Byte 0 picks the topic type, byte 1 the shape of
// the receiving member (its aircraft's surface count, its diagnoser's targets and signals); the
// rest is the serialized payload (encapsulation + CDR) as a DataReader hands it to the
// generated TopicDataType. Each sample that deserializes goes through what its consumer does
// with it: the sample check of components/sample_checks.h, then the conversion the consumer
// applies (components/msg_convert.h).
//
// FDISIM_FUZZ_WRITE_SEEDS=<dir>: writes one seed per topic type (a sound sample) and exits.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "components/msg_convert.h"
#include "components/sample_checks.h"
#include "dds/type_support.h"
#include "fdisim_run_control.h"
#include "fdisim_run_controlPubSubTypes.h"

namespace {

using namespace fdisim;
using eprosima::fastrtps::rtps::SerializedPayload_t;

struct Shape {
  int surfaces;  // 1..12
  int targets;   // 0..15
  std::vector<std::string> signals;
};

Shape shape_of(std::uint8_t b) {
  Shape s;
  s.surfaces = 1 + (b % 12);
  s.targets = (b >> 4) & 0x0f;
  s.signals.resize((b >> 2) % 48);
  for (std::size_t i = 0; i < s.signals.size(); ++i) s.signals[i] = "s" + std::to_string(i);
  return s;
}

components::CommandLimits limits_of(const Shape& s) {
  components::CommandLimits l;
  l.min_rad.assign(static_cast<std::size_t>(s.surfaces), -0.5);
  l.max_rad.assign(static_cast<std::size_t>(s.surfaces), 0.5);
  return l;
}

template <class T, class PubSub>
bool deserialize(const std::uint8_t* data, std::size_t size, T& out) {
  PubSub type;
  SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  return type.deserialize(&payload, &out);
}

// Whatever the sample holds, a conversion's output must be usable (forces the reads).
volatile double g_sink = 0.0;

// The member's reader decodes with the type dds/type_support.h gives (the run control's with
// the same CheckedPubSubType).
template <class T>
using TypeOf = typename dds::TopicTypeSupport<T>::PubSubType;

template <class T, class Consume>
void intake(const std::uint8_t* data, std::size_t size, Consume&& consume) {
  T sample;
  if (deserialize<T, TypeOf<T>>(data, size, sample)) consume(sample);
}

void one_input(std::uint8_t kind, const Shape& shape, const std::uint8_t* p, std::size_t n) {
  switch (kind % 13) {
    case 0:  // sensors' input: the plant's state
      intake<msg::AircraftState>(
          p, n, [](const auto& s) { g_sink = convert::truth_from_msg(s).air.airspeed_mps; });
      break;
    case 1:  // diagnoser's input: deflections
      intake<msg::SurfaceDeflections>(p, n, [](const auto&) {});
      break;
    case 2:  // plant's input: the autopilot's commands
      intake<msg::ActuatorCommands>(p, n, [&](const auto& c) {
        if (!components::first_invalid_field(c, limits_of(shape)).empty()) return;
        const auto in = convert::plant_input_from_msg(c);
        for (double v : in.command_rad) g_sink = v;
      });
      break;
    case 3:  // autopilot's and diagnosers' input: the sensor readings
      intake<msg::SensorReadings>(p, n, [](const auto& r) {
        if (!components::first_invalid_field(r).empty()) return;
        g_sink = convert::measurement_from_msg(r).airspeed_mps;
      });
      break;
    case 4:
      intake<msg::FaultTruth>(p, n, [](const auto&) {});
      break;
    case 5:
      intake<msg::RedundantSensorReadings>(
          p, n, [](const auto& r) { (void)components::first_invalid_field(r); });
      break;
    case 6:
      intake<msg::SensorFaultTruth>(p, n, [](const auto&) {});
      break;
    case 7:
      intake<msg::FaultEvents>(p, n, [](const auto&) {});
      break;
    case 8:
      intake<msg::Wind>(p, n, [](const auto&) {});
      break;
    case 9:  // recorder's input: a diagnosis
      intake<msg::Diagnosis>(p, n, [&](const auto& d) {
        (void)components::first_invalid_field(d, shape.targets, shape.signals);
      });
      break;
    case 10:  // plant's input: a diagnoser's excitation
      intake<msg::Excitation>(
          p, n, [&](const auto& e) { (void)components::first_invalid_field(e, shape.surfaces); });
      break;
    case 11: {  // coordinator's input: a member's report
      ctl::Report r;
      (void)deserialize<ctl::Report, dds::CheckedPubSubType<ctl::ReportPubSubType>>(p, n, r);
      break;
    }
    case 12: {  // member's input: the coordinator's grant
      ctl::Grant g;
      (void)deserialize<ctl::Grant, dds::CheckedPubSubType<ctl::GrantPubSubType>>(p, n, g);
      break;
    }
  }
}

template <class T, class PubSub>
void write_seed(const std::string& dir, int kind, T sample) {
  PubSub type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)() + 16);
  if (!type.serialize(&sample, &payload)) std::abort();
  std::ofstream out(dir + "/seed-" + std::to_string(kind), std::ios::binary);
  // Shape 0x15: 10 surfaces, 1 target, 5 signals.
  const char head[2] = {static_cast<char>(kind), static_cast<char>(0x15)};
  out.write(head, 2);
  out.write(reinterpret_cast<const char*>(payload.data), payload.length);
}

void write_seeds(const std::string& dir) {
  msg::ActuatorCommands c;
  c.count(2);
  c.throttle_cmd(0.5);
  msg::SurfaceDeflections d;
  d.count(2);
  msg::RedundantSensorReadings r;
  r.count(2);
  msg::Diagnosis g;
  g.isolated_target(-1);
  g.under_test(-1);
  g.signal_count(5);
  msg::Excitation e;
  e.surface(1);
  write_seed<msg::AircraftState, TypeOf<msg::AircraftState>>(dir, 0, {});
  write_seed<msg::SurfaceDeflections, TypeOf<msg::SurfaceDeflections>>(dir, 1, d);
  write_seed<msg::ActuatorCommands, TypeOf<msg::ActuatorCommands>>(dir, 2, c);
  write_seed<msg::SensorReadings, TypeOf<msg::SensorReadings>>(dir, 3, {});
  write_seed<msg::FaultTruth, TypeOf<msg::FaultTruth>>(dir, 4, {});
  write_seed<msg::RedundantSensorReadings, TypeOf<msg::RedundantSensorReadings>>(dir, 5, r);
  write_seed<msg::SensorFaultTruth, TypeOf<msg::SensorFaultTruth>>(dir, 6, {});
  write_seed<msg::FaultEvents, TypeOf<msg::FaultEvents>>(dir, 7, {});
  write_seed<msg::Wind, TypeOf<msg::Wind>>(dir, 8, {});
  write_seed<msg::Diagnosis, TypeOf<msg::Diagnosis>>(dir, 9, g);
  write_seed<msg::Excitation, TypeOf<msg::Excitation>>(dir, 10, e);
  ctl::Report rep;
  rep.member("autopilot");
  write_seed<ctl::Report, dds::CheckedPubSubType<ctl::ReportPubSubType>>(dir, 11, rep);
  write_seed<ctl::Grant, dds::CheckedPubSubType<ctl::GrantPubSubType>>(dir, 12, {});
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("FDISIM_FUZZ_WRITE_SEEDS")) {
    write_seeds(dir);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  one_input(data[0], shape_of(data[1]), data + 2, size - 2);
  return 0;
}
