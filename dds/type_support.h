// SPDX-License-Identifier: MIT
#pragma once

// The one place that maps a generated topic type to its Fast DDS TopicDataType. The
// multi-process runtime serves any topic whose C++ type appears here; adding a topic type is
// two lines: FDISIM_TOPIC_TYPE(...) below and the type in TopicTypes.

#include "fdisim_ctl.h"
#include "fdisim_ctlPubSubTypes.h"
#include "fdisim_diagnosis.h"
#include "fdisim_diagnosisPubSubTypes.h"
#include "fdisim_msgs.h"
#include "fdisim_msgsPubSubTypes.h"

namespace fdisim::dds {

/// TopicTypeSupport<T>::PubSubType is the fastddsgen TopicDataType of T.
template <class T>
struct TopicTypeSupport;

#define FDISIM_TOPIC_TYPE(T, PUBSUB) \
  template <>                        \
  struct TopicTypeSupport<T> {       \
    using PubSubType = PUBSUB;       \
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
