// The Fast DDS QoS of the transport: the participant QoS for a TransportConfig (the transport
// tuning of docs/transport.md §9 and the discovery mode: unicast peers, multicast, or a
// discovery-server client) and the DataWriter/DataReader QoS of a topic (topics.h). Kept apart from
// the backend so that tests can check them without creating entities (deploy/profiles/fastdds.xml
// mirrors them).
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "transport/transport.h"

namespace flam::transport::fastdds {

// Fast DDS discovery server GUID prefix for server id 0 ("DS" 00 "_EPROSIMA";
// docs/transport.md §11).
inline constexpr const char* kDiscoveryServerPrefix = "44.53.00.5f.45.50.52.4f.53.49.4d.41";

// UDP payload per datagram: fragments are then 65,324 B (docs/transport.md §9).
inline constexpr uint32_t kMaxMessageSize = 65500;

// How long a writer treats a sample it just sent as in flight, ignoring negative acknowledgments
// of it. Fast DDS's default 0 wakes its event thread for every sample sent, which then takes the
// writer's lock as the next write wants it: 12-13 us of a 65 us write (docs/transport.md §3).
inline constexpr int kNackSuppressionMs = 1;

// Builds the participant QoS. Throws TransportError for a config the host cannot honour (unknown
// interface). UDPv4, plus Fast DDS's shared-memory transport when config.shared_memory is set (off
// by default: kill -9 leaves /dev/shm segments behind, and processes that share /dev/shm talk
// through it even when they are meant to be on different hosts; docs/transport.md §4).
eprosima::fastdds::dds::DomainParticipantQos MakeParticipantQos(const TransportConfig& config);

// A writer / reader of `spec`: history, resource limits (`depth` samples per instance for up to
// max_instances keys), reliability, durability, payloads that may grow, no data sharing; writers
// also the config's heartbeat period and synchronous publication.
eprosima::fastdds::dds::DataWriterQos MakeDataWriterQos(const TopicSpec& spec,
                                                        const TransportConfig& config);
eprosima::fastdds::dds::DataReaderQos MakeDataReaderQos(const TopicSpec& spec);

}  // namespace flam::transport::fastdds
