// Fast DDS 2.9 backend: one DomainParticipant with one Publisher and one Subscriber in the run's
// partition; a DataWriter/DataReader per Writer/Reader. The message classes are fastddsgen's, so
// samples are (de)serialized straight from/into the application's objects.
#include <fmt/format.h>

#include <fastdds/dds/core/UserAllocatedSequence.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>

#include "common/log.h"
#include "common/shutdown.h"
#include "idl/fastdds/flamPubSubTypes.h"  // generated
#include "transport/backend.h"
#include "transport/fastdds/flow_controller_backoff.h"
#include "transport/fastdds/participant_qos.h"
#include "transport/fastdds/send_timeout_shortcut.h"
#include "transport/fastdds/thread_id_cache.h"

namespace flam::transport::detail {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

template <class T>
struct PubSub;
template <>
struct PubSub<msg::TrajectorySegment> {
  using Type = msg::TrajectorySegmentPubSubType;
};
template <>
struct PubSub<msg::LabelledSegment> {
  using Type = msg::LabelledSegmentPubSubType;
};
template <>
struct PubSub<msg::PolicyWeights> {
  using Type = msg::PolicyWeightsPubSubType;
};
template <>
struct PubSub<msg::ProcessStatus> {
  using Type = msg::ProcessStatusPubSubType;
};

std::string_view ReturnCodeName(const ReturnCode_t& rc) {
  static constexpr std::array<std::string_view, 14> kNames = {"OK",
                                                              "ERROR",
                                                              "UNSUPPORTED",
                                                              "BAD_PARAMETER",
                                                              "PRECONDITION_NOT_MET",
                                                              "OUT_OF_RESOURCES",
                                                              "NOT_ENABLED",
                                                              "IMMUTABLE_POLICY",
                                                              "INCONSISTENT_POLICY",
                                                              "ALREADY_DELETED",
                                                              "TIMEOUT",
                                                              "NO_DATA",
                                                              "ILLEGAL_OPERATION",
                                                              "NOT_ALLOWED_BY_SECURITY"};
  return rc() < kNames.size() ? kNames[rc()] : "unknown";
}

void Check(const ReturnCode_t& rc, std::string_view what) {
  if (rc != ReturnCode_t::RETCODE_OK) {
    throw TransportError(fmt::format("Fast DDS: {} failed: {}", what, ReturnCodeName(rc)));
  }
}

eprosima::fastrtps::Duration_t ToDuration(std::chrono::nanoseconds d) {
  const auto s = std::chrono::duration_cast<std::chrono::seconds>(d);
  return {static_cast<int32_t>(s.count()), static_cast<uint32_t>((d - s).count())};
}

class FastDdsParticipant;

// Wake-up state of one reader, shared with its listener and the shutdown callback.
struct DataEvents {
  std::mutex mu;
  std::condition_variable cv;
  uint64_t count = 0;  // guarded by mu: data-available notifications so far
};

template <class T>
class FastDdsWriter final : public WriterImpl<T>, private dds::DataWriterListener {
 public:
  FastDdsWriter(FastDdsParticipant& participant, const TopicSpec& spec);
  ~FastDdsWriter() override;

  WriteResult Write(const T& sample) override {
    // Fast DDS takes a non-const pointer but only reads the sample.
    const ReturnCode_t rc = writer_->write(const_cast<T*>(&sample), dds::HANDLE_NIL);
    if (rc == ReturnCode_t::RETCODE_OK) return WriteResult::kOk;
    if (rc == ReturnCode_t::RETCODE_TIMEOUT || rc == ReturnCode_t::RETCODE_OUT_OF_RESOURCES) {
      return WriteResult::kBackPressure;
    }
    throw TransportError(
        fmt::format("Fast DDS: write on {} failed: {}", topic_name_, ReturnCodeName(rc)));
  }
  int MatchedReaders() const override { return matched_.Get(); }
  bool WaitForReaders(int n, Clock::time_point deadline) const override {
    return matched_.WaitAtLeast(n, deadline);
  }
  bool WaitForAcknowledgments(std::chrono::milliseconds timeout) const override {
    // Fast DDS 2.9 answers RETCODE_ERROR, not RETCODE_TIMEOUT, when the acknowledgments did not
    // come in time (measured), so any failure here means "not acknowledged yet".
    const ReturnCode_t rc = writer_->wait_for_acknowledgments(ToDuration(timeout));
    return rc == ReturnCode_t::RETCODE_OK;
  }

 private:
  void on_publication_matched(dds::DataWriter*,
                              const dds::PublicationMatchedStatus& info) override {
    matched_.Set(info.current_count);
  }

  FastDdsParticipant& participant_;
  std::string topic_name_;
  dds::Topic* topic_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
  MatchCount matched_;
};

template <class T>
class FastDdsReader final : public ReaderImpl<T>, private dds::DataReaderListener {
 public:
  FastDdsReader(FastDdsParticipant& participant, const TopicSpec& spec);
  ~FastDdsReader() override;

  // Round robin over the instances (docs/transport.md §7): one sample of the next instance that
  // holds data after the one the previous take ended on, wrapping, until `max_samples`. Fast DDS's
  // take_next_sample serves the instances in handle order, so one writer's backlog came first on
  // every call and held back every other writer's samples.
  size_t TakeAvailable(std::vector<T>& out, size_t max_samples) override {
    {
      std::lock_guard lock(events_->mu);
      seen_ = events_->count;
    }
    size_t taken = 0;
    while (taken < max_samples) {
      out.emplace_back();
      void* slot = &out.back();  // deserialized in place
      dds::UserAllocatedSequence data(&slot, 1);
      infos_.length(0);  // Fast DDS requires both collections to be of equal length
      const ReturnCode_t rc = reader_->take_next_instance(data, infos_, 1, cursor_);
      if (rc == ReturnCode_t::RETCODE_NO_DATA) {
        out.pop_back();
        if (cursor_ == dds::HANDLE_NIL) break;  // no instance holds data
        cursor_ = dds::HANDLE_NIL;              // none after the cursor: wrap
        continue;
      }
      if (rc != ReturnCode_t::RETCODE_OK) {
        out.pop_back();
        common::WarnOnce(fmt::format("transport.fastdds.take.{}", topic_name_),
                         fmt::format("Fast DDS: take on {} failed: {}; the reader keeps going",
                                     topic_name_, ReturnCodeName(rc)));
        break;
      }
      cursor_ = infos_[0].instance_handle;
      if (!infos_[0].valid_data) {  // instance state change (a writer went away), not a sample
        out.pop_back();
        continue;
      }
      ++taken;
    }
    return taken;
  }
  void WaitForData(Clock::time_point deadline) override {
    std::unique_lock lock(events_->mu);
    events_->cv.wait_until(lock, deadline,
                           [&] { return events_->count != seen_ || common::ShutdownRequested(); });
  }
  int MatchedWriters() const override { return matched_.Get(); }
  bool WaitForWriters(int n, Clock::time_point deadline) const override {
    return matched_.WaitAtLeast(n, deadline);
  }

 private:
  void on_data_available(dds::DataReader*) override {
    std::lock_guard lock(events_->mu);
    ++events_->count;
    events_->cv.notify_all();
  }
  void on_subscription_matched(dds::DataReader*,
                               const dds::SubscriptionMatchedStatus& info) override {
    matched_.Set(info.current_count);
  }

  FastDdsParticipant& participant_;
  std::string topic_name_;
  dds::Topic* topic_ = nullptr;
  dds::DataReader* reader_ = nullptr;
  MatchCount matched_;
  std::shared_ptr<DataEvents> events_ = std::make_shared<DataEvents>();
  uint64_t seen_ = 0;  // events_->count when the last TakeAvailable began
  dds::SampleInfoSeq infos_{1};
  dds::InstanceHandle_t cursor_ = dds::HANDLE_NIL;  // instance the last sample was taken from
  int shutdown_callback_ = -1;
};

class FastDdsParticipant final : public ParticipantImpl {
 public:
  explicit FastDdsParticipant(const TransportConfig& config) : ParticipantImpl(config) {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    participant_ = factory->create_participant(config.domain, fastdds::MakeParticipantQos(config),
                                               nullptr, dds::StatusMask::none());
    if (participant_ == nullptr) {
      throw TransportError(fmt::format(
          "Fast DDS could not create a participant on domain {} (interface '{}'); see its log "
          "above{}",
          config.domain, config.interface, RefusedHint(config.security)));
    }
    try {
      RegisterType<msg::TrajectorySegment>();
      RegisterType<msg::LabelledSegment>();
      RegisterType<msg::PolicyWeights>();
      RegisterType<msg::ProcessStatus>();
      dds::PublisherQos pub_qos = dds::PUBLISHER_QOS_DEFAULT;
      pub_qos.partition().push_back(config.run.c_str());
      publisher_ = participant_->create_publisher(pub_qos, nullptr, dds::StatusMask::none());
      dds::SubscriberQos sub_qos = dds::SUBSCRIBER_QOS_DEFAULT;
      sub_qos.partition().push_back(config.run.c_str());
      subscriber_ = participant_->create_subscriber(sub_qos, nullptr, dds::StatusMask::none());
      if (publisher_ == nullptr || subscriber_ == nullptr) {
        throw TransportError(fmt::format(
            "Fast DDS could not create the publisher/subscriber for partition '{}'", config.run));
      }
    } catch (...) {
      Destroy();
      throw;
    }
  }
  ~FastDdsParticipant() override { Destroy(); }

  Vendor vendor() const override { return Vendor::kFastDds; }

  // A type name cannot be parenthesised as a template argument.
  // NOLINTBEGIN(bugprone-macro-parentheses)
#define FLAM_FASTDDS_ENDPOINTS(Type)                                                          \
  std::unique_ptr<WriterImpl<Type>> CreateWriter(const TopicSpec& spec, Tag<Type>) override { \
    return std::make_unique<FastDdsWriter<Type>>(*this, spec);                                \
  }                                                                                           \
  std::unique_ptr<ReaderImpl<Type>> CreateReader(const TopicSpec& spec, Tag<Type>) override { \
    return std::make_unique<FastDdsReader<Type>>(*this, spec);                                \
  }
  FLAM_FASTDDS_ENDPOINTS(msg::TrajectorySegment)
  FLAM_FASTDDS_ENDPOINTS(msg::LabelledSegment)
  FLAM_FASTDDS_ENDPOINTS(msg::PolicyWeights)
  FLAM_FASTDDS_ENDPOINTS(msg::ProcessStatus)
#undef FLAM_FASTDDS_ENDPOINTS
  // NOLINTEND(bugprone-macro-parentheses)

  dds::Publisher* publisher() { return publisher_; }
  dds::Subscriber* subscriber() { return subscriber_; }

  // The topic `name` of T, created on first use and shared by every endpoint on it.
  template <class T>
  dds::Topic* AcquireTopic(const std::string& name) {
    std::lock_guard lock(mu_);
    const std::string type_name = typename PubSub<T>::Type().getName();
    auto it = topics_.find(name);
    if (it != topics_.end()) {
      if (it->second.type_name != type_name) {
        throw TransportError(fmt::format("topic {} already has type {}, not {}", name,
                                         it->second.type_name, type_name));
      }
      ++it->second.users;
      return it->second.topic;
    }
    dds::Topic* topic = participant_->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) {
      throw TransportError(
          fmt::format("Fast DDS could not create topic {} of type {}", name, type_name));
    }
    topics_[name] = {topic, type_name, 1};
    return topic;
  }
  void ReleaseTopic(const std::string& name) {
    std::lock_guard lock(mu_);
    auto it = topics_.find(name);
    if (it == topics_.end() || --it->second.users > 0) return;
    const ReturnCode_t rc = participant_->delete_topic(it->second.topic);
    if (rc != ReturnCode_t::RETCODE_OK) {
      spdlog::warn("Fast DDS: delete_topic {} failed: {}", name, ReturnCodeName(rc));
    }
    topics_.erase(it);
  }

 private:
  template <class T>
  void RegisterType() {
    dds::TypeSupport type(new typename PubSub<T>::Type());
    // No TypeInformation/TypeObject on the wire: Cyclone drops endpoints that carry Fast DDS 2.9's
    // TypeInformation (docs/transport.md §8).
    type->auto_fill_type_information(false);
    type->auto_fill_type_object(false);
    Check(participant_->register_type(type), fmt::format("register_type {}", type.get_type_name()));
  }

  void Destroy() {
    if (participant_ == nullptr) return;
    const ReturnCode_t rc = participant_->delete_contained_entities();
    if (rc != ReturnCode_t::RETCODE_OK) {
      spdlog::warn("Fast DDS: delete_contained_entities failed: {}", ReturnCodeName(rc));
    }
    const ReturnCode_t rc2 =
        dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    if (rc2 != ReturnCode_t::RETCODE_OK) {
      spdlog::warn("Fast DDS: delete_participant failed: {}", ReturnCodeName(rc2));
    }
    participant_ = nullptr;
  }

  struct TopicEntry {
    dds::Topic* topic;
    std::string type_name;
    int users;
  };

  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::mutex mu_;
  std::map<std::string, TopicEntry> topics_;  // guarded by mu_
};

template <class T>
FastDdsWriter<T>::FastDdsWriter(FastDdsParticipant& participant, const TopicSpec& spec)
    : participant_(participant), topic_name_(spec.name) {
  topic_ = participant_.AcquireTopic<T>(spec.name);
  const dds::DataWriterQos qos = fastdds::MakeDataWriterQos(spec, participant.config());
  writer_ = participant_.publisher()->create_datawriter(topic_, qos, this,
                                                        dds::StatusMask::publication_matched());
  if (writer_ == nullptr) {
    participant_.ReleaseTopic(topic_name_);
    throw TransportError(
        fmt::format("Fast DDS could not create a writer on {} (QoS rejected; see its "
                    "log){}",
                    spec.name, DeniedHint(participant_.config().security)));
  }
}

template <class T>
FastDdsWriter<T>::~FastDdsWriter() {
  if (writer_->set_listener(nullptr) != ReturnCode_t::RETCODE_OK) {
    spdlog::warn("Fast DDS: removing the listener of the writer on {} failed", topic_name_);
  }
  const ReturnCode_t rc = participant_.publisher()->delete_datawriter(writer_);
  if (rc != ReturnCode_t::RETCODE_OK) {
    spdlog::warn("Fast DDS: delete_datawriter on {} failed: {}", topic_name_, ReturnCodeName(rc));
  }
  participant_.ReleaseTopic(topic_name_);
}

template <class T>
FastDdsReader<T>::FastDdsReader(FastDdsParticipant& participant, const TopicSpec& spec)
    : participant_(participant), topic_name_(spec.name) {
  topic_ = participant_.AcquireTopic<T>(spec.name);
  const dds::DataReaderQos qos = fastdds::MakeDataReaderQos(spec);
  dds::StatusMask mask = dds::StatusMask::data_available();
  mask << dds::StatusMask::subscription_matched();
  reader_ = participant_.subscriber()->create_datareader(topic_, qos, this, mask);
  if (reader_ == nullptr) {
    participant_.ReleaseTopic(topic_name_);
    throw TransportError(
        fmt::format("Fast DDS could not create a reader on {} (QoS rejected; see its "
                    "log){}",
                    spec.name, DeniedHint(participant_.config().security)));
  }
  shutdown_callback_ = common::AddShutdownCallback([events = events_] {
    std::lock_guard lock(events->mu);
    events->cv.notify_all();
  });
}

template <class T>
FastDdsReader<T>::~FastDdsReader() {
  common::RemoveShutdownCallback(shutdown_callback_);
  if (reader_->set_listener(nullptr) != ReturnCode_t::RETCODE_OK) {
    spdlog::warn("Fast DDS: removing the listener of the reader on {} failed", topic_name_);
  }
  const ReturnCode_t rc = participant_.subscriber()->delete_datareader(reader_);
  if (rc != ReturnCode_t::RETCODE_OK) {
    spdlog::warn("Fast DDS: delete_datareader on {} failed: {}", topic_name_, ReturnCodeName(rc));
  }
  participant_.ReleaseTopic(topic_name_);
}

}  // namespace

std::unique_ptr<ParticipantImpl> CreateFastDdsParticipant(const TransportConfig& config) {
  static std::once_flag process_wide_once;  // process-wide: the first participant sets them
  std::call_once(process_wide_once, [&config] {
    fastdds::SetThreadIdCache(config.thread_id_cache);
    fastdds::SetSendTimeoutShortcut(config.send_timeout_shortcut);
    fastdds::SetFlowControllerBackoff(config.flow_controller_backoff);
  });
  return std::make_unique<FastDdsParticipant>(config);
}

}  // namespace flam::transport::detail
