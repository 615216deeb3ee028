// deploy/profiles/ mirror what transport sets programmatically for a default TransportConfig:
// cyclonedds.xml is the configuration the Cyclone backend generates (the same XML once comments and
// layout are dropped) and Cyclone accepts it; fastdds.xml's participant profile has the participant
// QoS of MakeParticipantQos, its endpoint profiles the writer and reader QoS of every topic
// (topics.cc), and their publisher/subscriber QoS the run's partition.
#include <dds/dds.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/system/system_run.h"
#include "transport/cyclone/config_xml.h"
#include "transport/fastdds/participant_qos.h"

namespace flam::system_test {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

constexpr int kDomain = 126;

std::string Profile(const std::string& name) {
  const auto path = SourceDir() / "deploy" / "profiles" / name;
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The XML without its declaration, comments, namespace and the white space between elements.
std::string Canonical(std::string xml) {
  xml = std::regex_replace(xml, std::regex(R"(<\?xml[^>]*\?>)"), "");
  xml = std::regex_replace(xml, std::regex(R"(<!--[\s\S]*?-->)"), "");
  xml = std::regex_replace(xml, std::regex(R"( xmlns="[^"]*")"), "");
  xml = std::regex_replace(xml, std::regex(R"(>\s+<)"), "><");
  return std::regex_replace(xml, std::regex(R"(^\s+|\s+$)"), "");
}

TEST(ProfilesTest, CycloneConfigIsWhatTheCycloneBackendGenerates) {
  const std::string file = Profile("cyclonedds.xml");
  ASSERT_FALSE(file.empty()) << "deploy/profiles/cyclonedds.xml is missing";
  EXPECT_EQ(Canonical(file), transport::cyclone::MakeConfigXml(transport::TransportConfig{}, {}));
  const dds_entity_t domain = dds_create_domain(kDomain, file.c_str());
  EXPECT_GT(domain, 0) << "Cyclone refused the file: " << dds_strretcode(domain);
  if (domain > 0) dds_delete(domain);
}

class FastDdsProfilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto path = SourceDir() / "deploy" / "profiles" / "fastdds.xml";
    ASSERT_EQ(factory_->load_XML_profiles_file(path.string()), ReturnCode_t::RETCODE_OK)
        << "Fast DDS refused " << path;
  }
  dds::DomainParticipantFactory* factory_ = dds::DomainParticipantFactory::get_instance();
};

const UDPv4TransportDescriptor& OnlyUdp(const dds::DomainParticipantQos& qos) {
  EXPECT_EQ(qos.transport().user_transports.size(), 1u);
  const auto udp =
      std::dynamic_pointer_cast<UDPv4TransportDescriptor>(qos.transport().user_transports.at(0));
  if (!udp) throw std::runtime_error("the user transport is not UDPv4");
  return *udp;
}

TEST_F(FastDdsProfilesTest, ParticipantProfileHasTheTransportsParticipantQos) {
  dds::DomainParticipantQos file;
  ASSERT_EQ(factory_->get_participant_qos_from_profile("flam_participant", file),
            ReturnCode_t::RETCODE_OK);
  const dds::DomainParticipantQos code =
      transport::fastdds::MakeParticipantQos(transport::TransportConfig{});
  EXPECT_EQ(file.transport().use_builtin_transports, code.transport().use_builtin_transports);
  EXPECT_EQ(file.transport().send_socket_buffer_size, code.transport().send_socket_buffer_size);
  EXPECT_EQ(file.transport().listen_socket_buffer_size, code.transport().listen_socket_buffer_size);
  const auto& fu = OnlyUdp(file);
  const auto& cu = OnlyUdp(code);
  EXPECT_EQ(fu.sendBufferSize, cu.sendBufferSize);
  EXPECT_EQ(fu.receiveBufferSize, cu.receiveBufferSize);
  EXPECT_EQ(fu.maxMessageSize, cu.maxMessageSize);
  EXPECT_EQ(fu.maxInitialPeersRange, cu.maxInitialPeersRange);
  EXPECT_EQ(fu.interfaceWhiteList, cu.interfaceWhiteList);
  const auto& fb = file.wire_protocol().builtin;
  const auto& cb = code.wire_protocol().builtin;
  EXPECT_EQ(fb.discovery_config.discoveryProtocol, cb.discovery_config.discoveryProtocol);
  EXPECT_EQ(fb.discovery_config.leaseDuration, cb.discovery_config.leaseDuration);
  EXPECT_EQ(fb.discovery_config.leaseDuration_announcementperiod,
            cb.discovery_config.leaseDuration_announcementperiod);
  EXPECT_EQ(fb.metatrafficUnicastLocatorList, cb.metatrafficUnicastLocatorList);
  EXPECT_EQ(fb.metatrafficMulticastLocatorList, cb.metatrafficMulticastLocatorList);
  EXPECT_EQ(fb.initialPeersList, cb.initialPeersList);
  EXPECT_EQ(fb.readerHistoryMemoryPolicy, cb.readerHistoryMemoryPolicy);
  EXPECT_EQ(fb.writerHistoryMemoryPolicy, cb.writerHistoryMemoryPolicy);
  EXPECT_EQ(fb.typelookup_config.use_client, cb.typelookup_config.use_client);
  EXPECT_EQ(fb.typelookup_config.use_server, cb.typelookup_config.use_server);
  EXPECT_EQ(file.wire_protocol().default_unicast_locator_list,
            code.wire_protocol().default_unicast_locator_list);
  EXPECT_EQ(file.wire_protocol().default_multicast_locator_list,
            code.wire_protocol().default_multicast_locator_list);
}

// The QoS fields the backend sets (MakeDataWriterQos / MakeDataReaderQos) are the same.
template <class Qos>
void ExpectSameTopicQos(const Qos& file, const Qos& code) {
  EXPECT_EQ(file.history().kind, code.history().kind);
  EXPECT_EQ(file.history().depth, code.history().depth);
  EXPECT_EQ(file.resource_limits().max_samples, code.resource_limits().max_samples);
  EXPECT_EQ(file.resource_limits().max_instances, code.resource_limits().max_instances);
  EXPECT_EQ(file.resource_limits().max_samples_per_instance,
            code.resource_limits().max_samples_per_instance);
  EXPECT_EQ(file.resource_limits().allocated_samples, code.resource_limits().allocated_samples);
  EXPECT_EQ(file.reliability().kind, code.reliability().kind);
  EXPECT_EQ(file.reliability().max_blocking_time, code.reliability().max_blocking_time);
  EXPECT_EQ(file.durability().kind, code.durability().kind);
  EXPECT_EQ(file.endpoint().history_memory_policy, code.endpoint().history_memory_policy);
  EXPECT_EQ(file.data_sharing().kind(), code.data_sharing().kind());
}

TEST_F(FastDdsProfilesTest, EndpointProfilesHaveTheTopicsQos) {
  dds::DomainParticipantQos qos;
  ASSERT_EQ(factory_->get_participant_qos_from_profile("flam_participant", qos),
            ReturnCode_t::RETCODE_OK);
  dds::DomainParticipant* participant = factory_->create_participant(kDomain, qos);
  ASSERT_NE(participant, nullptr);
  dds::Publisher* publisher = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::Subscriber* subscriber = participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  ASSERT_NE(publisher, nullptr);
  ASSERT_NE(subscriber, nullptr);
  const transport::TransportConfig config;
  for (const transport::TopicSpec& spec : {transport::SegmentsTopic(), transport::LabelledTopic(),
                                           transport::WeightsTopic(), transport::StatusTopic()}) {
    SCOPED_TRACE(spec.name);
    dds::DataWriterQos writer;
    ASSERT_EQ(publisher->get_datawriter_qos_from_profile(spec.name, writer),
              ReturnCode_t::RETCODE_OK);
    const dds::DataWriterQos code_writer = transport::fastdds::MakeDataWriterQos(spec, config);
    ExpectSameTopicQos(writer, code_writer);
    EXPECT_EQ(writer.reliable_writer_qos().times.heartbeatPeriod,
              code_writer.reliable_writer_qos().times.heartbeatPeriod);
    EXPECT_EQ(writer.reliable_writer_qos().times.nackSupressionDuration,
              code_writer.reliable_writer_qos().times.nackSupressionDuration);
    EXPECT_EQ(writer.publish_mode().kind, code_writer.publish_mode().kind);
    dds::DataReaderQos reader;
    ASSERT_EQ(subscriber->get_datareader_qos_from_profile(spec.name, reader),
              ReturnCode_t::RETCODE_OK);
    const dds::DataReaderQos code_reader = transport::fastdds::MakeDataReaderQos(spec);
    ExpectSameTopicQos(reader, code_reader);
    EXPECT_EQ(reader.reliable_reader_qos().times.heartbeatResponseDelay,
              code_reader.reliable_reader_qos().times.heartbeatResponseDelay);
    dds::PublisherQos pub;
    ASSERT_EQ(participant->get_publisher_qos_from_profile(spec.name, pub),
              ReturnCode_t::RETCODE_OK);
    EXPECT_EQ(pub.partition().names(), std::vector<std::string>{config.run});
    dds::SubscriberQos sub;
    ASSERT_EQ(participant->get_subscriber_qos_from_profile(spec.name, sub),
              ReturnCode_t::RETCODE_OK);
    EXPECT_EQ(sub.partition().names(), std::vector<std::string>{config.run});
  }
  participant->delete_contained_entities();
  factory_->delete_participant(participant);
}

}  // namespace
}  // namespace flam::system_test
