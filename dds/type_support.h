// SPDX-License-Identifier: MIT
#pragma once

// The one place that maps a generated topic type to its Fast DDS TopicDataType. The
// multi-process runtime serves any topic whose C++ type appears here; adding a topic type is
// two lines: FDISIM_TOPIC_TYPE(...) below and the type in TopicTypes.

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include "fdisim_ctl.h"
#include "fdisim_ctlPubSubTypes.h"
#include "fdisim_diagnosis.h"
#include "fdisim_diagnosisPubSubTypes.h"
#include "fdisim_msgs.h"
#include "fdisim_msgsPubSubTypes.h"

namespace fdisim::dds {

/// A fastddsgen TopicDataType that refuses a payload it cannot decode instead of throwing: the
/// generated deserialize() catches only Fast CDR's NotEnoughMemoryException, so a payload with a
/// bad encapsulation (BadParamException), read on a middleware thread, ended the member in
/// std::terminate (found by tests/fuzz/fuzz_sample). Fast DDS drops a sample whose
/// deserialize() returns false.
template <class Generated>
class CheckedPubSubType final : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

/// TopicTypeSupport<T>::PubSubType is the fastddsgen TopicDataType of T (checked, above).
template <class T>
struct TopicTypeSupport;

#define FDISIM_TOPIC_TYPE(T, PUBSUB)              \
  template <>                                     \
  struct TopicTypeSupport<T> {                    \
    using PubSubType = CheckedPubSubType<PUBSUB>; \
  }

FDISIM_TOPIC_TYPE(msg::AircraftState, msg::AircraftStatePubSubType);
FDISIM_TOPIC_TYPE(msg::SurfaceDeflections, msg::SurfaceDeflectionsPubSubType);
FDISIM_TOPIC_TYPE(msg::ActuatorCommands, msg::ActuatorCommandsPubSubType);
FDISIM_TOPIC_TYPE(msg::SensorReadings, msg::SensorReadingsPubSubType);
FDISIM_TOPIC_TYPE(msg::FaultTruth, msg::FaultTruthPubSubType);
FDISIM_TOPIC_TYPE(msg::RedundantSensorReadings, msg::RedundantSensorReadingsPubSubType);
FDISIM_TOPIC_TYPE(msg::SensorFaultTruth, msg::SensorFaultTruthPubSubType);
FDISIM_TOPIC_TYPE(msg::FaultEvents, msg::FaultEventsPubSubType);
FDISIM_TOPIC_TYPE(msg::Wind, msg::WindPubSubType);
FDISIM_TOPIC_TYPE(msg::Diagnosis, msg::DiagnosisPubSubType);
FDISIM_TOPIC_TYPE(msg::Excitation, msg::ExcitationPubSubType);
// `fdisim ctl` and the coordinator's answer (control plane: not in TopicTypes, no component
// publishes them).
FDISIM_TOPIC_TYPE(ctl::Command, ctl::CommandPubSubType);
FDISIM_TOPIC_TYPE(ctl::CommandAck, ctl::CommandAckPubSubType);

template <class... Ts>
struct TypeList {};

/// Every type a component may publish or read (each needs a TopicTypeSupport above).
using TopicTypes =
    TypeList<msg::AircraftState, msg::SurfaceDeflections, msg::ActuatorCommands,
             msg::SensorReadings, msg::FaultTruth, msg::RedundantSensorReadings,
             msg::SensorFaultTruth, msg::FaultEvents, msg::Wind, msg::Diagnosis, msg::Excitation>;

}  // namespace fdisim::dds
