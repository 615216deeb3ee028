// Cyclone DDS 0.10 backend (C API; there is no cyclonedds-cxx on Debian 12). The domain is created
// explicitly from a generated XML configuration (cyclone/config_xml.h); one participant with one
// publisher and one subscriber in the run's partition; a writer/reader per Writer/Reader. Writers
// hand Cyclone a view of the sample as an idlc C struct; readers take the serialized sample and
// deserialize it into the message class (cyclone/convert.h).
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <unordered_set>

#include "common/log.h"
#include "common/shutdown.h"
#include "transport/backend.h"
#include "transport/cyclone/config_xml.h"
#include "transport/cyclone/convert.h"
#include "transport/host_network.h"

namespace flam::transport::detail {
namespace {

using cyclone::CType;

// Returns `rc` when it is a valid entity handle/count, throws naming `what` when it is an error.
dds_entity_t Check(dds_entity_t rc, std::string_view what) {
  if (rc < 0) {
    throw TransportError(fmt::format("Cyclone DDS: {} failed: {}", what, dds_strretcode(rc)));
  }
  return rc;
}

// Check for entities DDS-Security may refuse: the error then says which permissions to look at.
dds_entity_t CheckAllowed(dds_entity_t rc, std::string_view what, const SecurityConfig& security) {
  if (rc == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) {
    throw TransportError(fmt::format("Cyclone DDS: {} failed: {}{}", what, dds_strretcode(rc),
                                     DeniedHint(security)));
  }
  return Check(rc, what);
}

void DeleteEntity(dds_entity_t entity, std::string_view what) {
  if (entity <= 0) return;
  const dds_return_t rc = dds_delete(entity);
  if (rc != DDS_RETCODE_OK)
    spdlog::warn("Cyclone DDS: deleting {} failed: {}", what, dds_strretcode(rc));
}

dds_duration_t ToDdsDuration(std::chrono::nanoseconds d) {
  return static_cast<dds_duration_t>(d.count());
}

// The process's Cyclone domains: a domain is created once per id (dds_create_domain refuses a
// second time) and shared by every participant of this process on that id.
class DomainRegistry {
 public:
  static DomainRegistry& Get() {
    static DomainRegistry* registry = new DomainRegistry();  // participants may outlive statics
    return *registry;
  }

  void Acquire(int domain_id, const std::string& xml) {
    std::lock_guard lock(mu_);
    auto it = domains_.find(domain_id);
    if (it != domains_.end()) {
      if (it->second.xml != xml) {
        throw TransportError(fmt::format(
            "Cyclone DDS: domain {} is already open in this process with a different transport "
            "configuration (interface, peers, multicast, buffers); one process uses one "
            "configuration per domain",
            domain_id));
      }
      ++it->second.users;
      return;
    }
    const dds_entity_t domain =
        dds_create_domain(static_cast<dds_domainid_t>(domain_id), xml.c_str());
    if (domain < 0) {
      throw TransportError(fmt::format(
          "Cyclone DDS could not create domain {}: {} (its log above names the cause; all "
          "participant indices taken means more than max_participants_per_host participants on "
          "this host)",
          domain_id, dds_strretcode(domain)));
    }
    domains_[domain_id] = {domain, xml, 1};
  }

  void Release(int domain_id) {
    std::lock_guard lock(mu_);
    auto it = domains_.find(domain_id);
    if (it == domains_.end() || --it->second.users > 0) return;
    DeleteEntity(it->second.domain, fmt::format("domain {}", domain_id));
    domains_.erase(it);
  }

 private:
  struct Entry {
    dds_entity_t domain;
    std::string xml;
    int users;
  };
  std::mutex mu_;
  std::map<int, Entry> domains_;  // guarded by mu_
};

// dds_qos_t owner.
class Qos {
 public:
  Qos() : qos_(dds_create_qos()) {}
  ~Qos() { dds_delete_qos(qos_); }
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

// DDS-Security with Cyclone's builtin plugins (docs/security.md): the plugin libraries and the
// files of `security` as participant properties. The plugins are found at build time
// (FLAM_CYCLONE_SECURITY_DIR, idl/CMakeLists.txt).
void ApplySecurity(const Qos& qos, const SecurityConfig& security) {
  if (!security.enable) return;
  const std::string dir = FLAM_CYCLONE_SECURITY_DIR;
  if (dir.empty()) {
    throw TransportError(
        "transport.security.enable with dds=cyclone: Cyclone's security plugins "
        "(libdds_security_auth.so, _ac, _crypto; Debian package libddsc0debian) were not found "
        "when this program was built; install them and rebuild, or use dds=fastdds");
  }
  const auto set = [&](const char* name, const std::string& value) {
    dds_qset_prop(qos.get(), name, value.c_str());
  };
  const auto plugin = [&](std::string_view kind, std::string_view library, std::string_view init,
                          std::string_view finalize) {
    set(fmt::format("dds.sec.{}.library.path", kind).c_str(),
        fmt::format("{}/libdds_security_{}.so", dir, library));
    set(fmt::format("dds.sec.{}.library.init", kind).c_str(), std::string(init));
    set(fmt::format("dds.sec.{}.library.finalize", kind).c_str(), std::string(finalize));
  };
  plugin("auth", "auth", "init_authentication", "finalize_authentication");
  plugin("access", "ac", "init_access_control", "finalize_access_control");
  plugin("crypto", "crypto", "init_crypto", "finalize_crypto");
  const auto file = [](const std::string& path) {
    return "file:" + std::filesystem::absolute(path).string();
  };
  set("dds.sec.auth.identity_ca", file(security.identity_ca));
  set("dds.sec.auth.identity_certificate", file(security.certificate));
  set("dds.sec.auth.private_key", file(security.private_key));
  set("dds.sec.access.permissions_ca", file(security.permissions_ca));
  set("dds.sec.access.governance", file(security.governance));
  set("dds.sec.access.permissions", file(security.permissions));
}

// Endpoint QoS of `spec` with the given history side (writer or reader).
void ApplySpec(const Qos& qos, const TopicSpec& spec, History kind, int depth) {
  dds_qset_reliability(qos.get(),
                       spec.reliability == Reliability::kReliable ? DDS_RELIABILITY_RELIABLE
                                                                  : DDS_RELIABILITY_BEST_EFFORT,
                       ToDdsDuration(spec.max_blocking_time));
  const bool tl = spec.durability == Durability::kTransientLocal;
  dds_qset_durability(qos.get(), tl ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos.get(),
                   kind == History::kKeepAll ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST, depth);
  dds_qset_resource_limits(qos.get(), spec.max_instances * depth, spec.max_instances, depth);
  if (tl) {
    // Cyclone keeps durability_service.history samples per instance for late joiners (its default
    // is keep-last 1, whatever the writer's history).
    dds_qset_durability_service(qos.get(), 0, DDS_HISTORY_KEEP_LAST, depth,
                                spec.max_instances * depth, spec.max_instances, depth);
  }
  // XCDR1 only: Fast DDS 2.9 has no XCDR2 (docs/transport.md §8).
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos.get(), 1, &xcdr1);
}

class CycloneParticipant;

template <class T>
class CycloneWriter final : public WriterImpl<T> {
 public:
  CycloneWriter(CycloneParticipant& participant, const TopicSpec& spec);
  ~CycloneWriter() override {
    DeleteEntity(writer_, "writer on " + topic_name_);
    DeleteEntity(topic_, "topic " + topic_name_);
  }

  WriteResult Write(const T& sample) override {
    typename CType<T>::Type c{};
    cyclone::ToC(sample, c, scratch_);
    const dds_return_t rc = dds_write(writer_, &c);
    if (rc == DDS_RETCODE_OK) return WriteResult::kOk;
    if (rc == DDS_RETCODE_TIMEOUT) return WriteResult::kBackPressure;
    throw TransportError(
        fmt::format("Cyclone DDS: write on {} failed: {}", topic_name_, dds_strretcode(rc)));
  }
  int MatchedReaders() const override { return matched_.Get(); }
  bool WaitForReaders(int n, Clock::time_point deadline) const override {
    return matched_.WaitAtLeast(n, deadline);
  }
  bool WaitForAcknowledgments(std::chrono::milliseconds timeout) const override {
    const dds_return_t rc = dds_wait_for_acks(writer_, ToDdsDuration(timeout));
    if (rc == DDS_RETCODE_OK) return true;
    if (rc == DDS_RETCODE_TIMEOUT) return false;
    throw TransportError(fmt::format("Cyclone DDS: wait_for_acks on {} failed: {}", topic_name_,
                                     dds_strretcode(rc)));
  }

 private:
  static void OnMatched(dds_entity_t, const dds_publication_matched_status_t status, void* arg) {
    static_cast<MatchCount*>(arg)->Set(static_cast<int>(status.current_count));
  }

  std::string topic_name_;
  MatchCount matched_;
  cyclone::ViewScratch scratch_;
  dds_entity_t topic_ = 0;
  dds_entity_t writer_ = 0;
};

template <class T>
class CycloneReader final : public ReaderImpl<T> {
 public:
  CycloneReader(CycloneParticipant& participant, const TopicSpec& spec);
  ~CycloneReader() override {
    common::RemoveShutdownCallback(shutdown_callback_);
    DeleteEntity(waitset_, "waitset on " + topic_name_);
    DeleteEntity(guard_, "guard condition on " + topic_name_);
    DeleteEntity(reader_, "reader on " + topic_name_);  // also deletes its read condition
    DeleteEntity(topic_, "topic " + topic_name_);
  }

  // Takes the serialized samples (dds_takecdr_instance) and deserializes each straight into a T:
  // no intermediate C struct (convert.h). Round robin over the instances (docs/transport.md §7), as
  // the Fast DDS reader: one sample of each instance that holds data in turn, until `max_samples`.
  // Cyclone's take serves the instance that has held data longest, all of its samples first, so one
  // writer's backlog held back every other writer's samples.
  size_t TakeAvailable(std::vector<T>& out, size_t max_samples) override {
    LearnInstances();
    size_t taken = 0;
    while (taken < max_samples && !active_.empty()) {
      if (cursor_ >= active_.size()) cursor_ = 0;
      const dds_instance_handle_t instance = active_[cursor_];
      ddsi_serdata* sample = nullptr;
      dds_sample_info_t info;
      const dds_return_t n =
          dds_takecdr_instance(reader_, &sample, 1, &info, instance, DDS_ANY_STATE);
      if (n <= 0) {  // the instance is empty (0) or gone (< 0): learnt again when data comes
        active_set_.erase(instance);
        active_.erase(active_.begin() + static_cast<std::ptrdiff_t>(cursor_));
        continue;
      }
      // An invalid sample is an instance state change (a writer went away): no data.
      if (info.valid_data && Deserialize(*sample, out)) ++taken;
      ddsi_serdata_unref(sample);
      ++cursor_;
    }
    return taken;
  }
  void WaitForData(Clock::time_point deadline) override {
    const auto now = Clock::now();
    if (deadline <= now) return;
    const dds_duration_t timeout =
        deadline == Clock::time_point::max() ? DDS_INFINITY : ToDdsDuration(deadline - now);
    const dds_return_t rc = dds_waitset_wait(waitset_, nullptr, 0, timeout);
    if (rc < 0) {
      throw TransportError(fmt::format("Cyclone DDS: waitset wait on {} failed: {}", topic_name_,
                                       dds_strretcode(rc)));
    }
  }
  int MatchedWriters() const override { return matched_.Get(); }
  bool WaitForWriters(int n, Clock::time_point deadline) const override {
    return matched_.WaitAtLeast(n, deadline);
  }

 private:
  static void OnMatched(dds_entity_t, const dds_subscription_matched_status_t status, void* arg) {
    static_cast<MatchCount*>(arg)->Set(static_cast<int>(status.current_count));
  }

  // Appends `sample` to `out`; false (and a warning, once) when it does not deserialize, which
  // Cyclone's own validation of the CDR on receipt makes unexpected.
  bool Deserialize(const ddsi_serdata& sample, std::vector<T>& out) const {
    ddsrt_iovec_t cdr{};
    ddsi_serdata* ref = ddsi_serdata_to_ser_ref(&sample, 0, ddsi_serdata_size(&sample), &cdr);
    out.emplace_back();
    const auto error = cyclone::FromCdr(
        std::span<const char>(static_cast<const char*>(cdr.iov_base), cdr.iov_len), out.back());
    ddsi_serdata_to_ser_unref(ref, &cdr);
    if (!error) return true;
    out.pop_back();
    common::WarnOnce(fmt::format("transport.cyclone.deserialize.{}", topic_name_),
                     fmt::format("Cyclone DDS: dropped a sample on {}: {}", topic_name_, *error));
    return false;
  }

  // Adds the instances of the samples that arrived since the last call to active_: reads them
  // (which marks them read, and costs a reference each) without taking them.
  void LearnInstances() {
    constexpr uint32_t kBatch = 64;
    for (;;) {
      ddsi_serdata* samples[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n =
          dds_readcdr(reader_, samples, kBatch, infos, DDS_NOT_READ_SAMPLE_STATE);
      if (n < 0) {
        common::WarnOnce(fmt::format("transport.cyclone.read.{}", topic_name_),
                         fmt::format("Cyclone DDS: read on {} failed: {}; the reader keeps going",
                                     topic_name_, dds_strretcode(n)));
        return;
      }
      for (dds_return_t i = 0; i < n; ++i) {
        if (active_set_.insert(infos[i].instance_handle).second) {
          active_.push_back(infos[i].instance_handle);
        }
        ddsi_serdata_unref(samples[i]);
      }
      if (static_cast<uint32_t>(n) < kBatch) return;
    }
  }

  std::string topic_name_;
  MatchCount matched_;
  dds_entity_t topic_ = 0;
  dds_entity_t reader_ = 0;
  dds_entity_t guard_ = 0;    // set on shutdown
  dds_entity_t waitset_ = 0;  // read condition (any sample present) + guard
  // Instances that may hold data, in the order they are served, and where the next take starts.
  std::vector<dds_instance_handle_t> active_;
  std::unordered_set<dds_instance_handle_t> active_set_;
  size_t cursor_ = 0;
  int shutdown_callback_ = -1;
};

class CycloneParticipant final : public ParticipantImpl {
 public:
  explicit CycloneParticipant(const TransportConfig& config) : ParticipantImpl(config) {
    cyclone::ConfigXmlOptions options;
    options.rmem_max = ReadRmemMax();
    options.wmem_max = ReadWmemMax();
    // Developer aid: FLAM_CYCLONE_TRACE=<path> makes Cyclone write the configuration it actually
    // uses to <path>.<pid> (docs/transport.md §9: how to check that a setting took effect), and
    // with FLAM_CYCLONE_TRACE_CATEGORIES=trace everything it does (DDS-Security handshakes
    // included).
    if (const char* trace = std::getenv("FLAM_CYCLONE_TRACE"); trace != nullptr && *trace != '\0') {
      options.trace_file = fmt::format("{}.{}", trace, getpid());
    }
    DomainRegistry::Get().Acquire(config.domain, cyclone::MakeConfigXml(config, options));
    try {
      Qos participant_qos;
      ApplySecurity(participant_qos, config.security);
      const dds_entity_t participant = dds_create_participant(
          static_cast<dds_domainid_t>(config.domain), participant_qos.get(), nullptr);
      if (participant < 0) {
        throw TransportError(
            fmt::format("Cyclone DDS: create_participant on domain {} failed: {}{}", config.domain,
                        dds_strretcode(participant), RefusedHint(config.security)));
      }
      participant_ = participant;
      Qos qos;
      const char* partition = config.run.c_str();
      dds_qset_partition(qos.get(), 1, &partition);
      publisher_ =
          Check(dds_create_publisher(participant_, qos.get(), nullptr), "create_publisher");
      subscriber_ =
          Check(dds_create_subscriber(participant_, qos.get(), nullptr), "create_subscriber");
    } catch (...) {
      Destroy();
      throw;
    }
  }
  ~CycloneParticipant() override { Destroy(); }

  Vendor vendor() const override { return Vendor::kCyclone; }

  // A type name cannot be parenthesised as a template argument.
  // NOLINTBEGIN(bugprone-macro-parentheses)
#define FLAM_CYCLONE_ENDPOINTS(Type)                                                          \
  std::unique_ptr<WriterImpl<Type>> CreateWriter(const TopicSpec& spec, Tag<Type>) override { \
    return std::make_unique<CycloneWriter<Type>>(*this, spec);                                \
  }                                                                                           \
  std::unique_ptr<ReaderImpl<Type>> CreateReader(const TopicSpec& spec, Tag<Type>) override { \
    return std::make_unique<CycloneReader<Type>>(*this, spec);                                \
  }
  FLAM_CYCLONE_ENDPOINTS(msg::TrajectorySegment)
  FLAM_CYCLONE_ENDPOINTS(msg::LabelledSegment)
  FLAM_CYCLONE_ENDPOINTS(msg::PolicyWeights)
  FLAM_CYCLONE_ENDPOINTS(msg::ProcessStatus)
#undef FLAM_CYCLONE_ENDPOINTS
  // NOLINTEND(bugprone-macro-parentheses)

  dds_entity_t participant() const { return participant_; }
  dds_entity_t publisher() const { return publisher_; }
  dds_entity_t subscriber() const { return subscriber_; }

 private:
  void Destroy() {
    DeleteEntity(participant_, "participant");  // with its publisher and subscriber
    participant_ = 0;
    DomainRegistry::Get().Release(config().domain);
  }

  dds_entity_t participant_ = 0;
  dds_entity_t publisher_ = 0;
  dds_entity_t subscriber_ = 0;
};

template <class T>
dds_entity_t CreateTopic(const CycloneParticipant& participant, const TopicSpec& spec) {
  return CheckAllowed(dds_create_topic(participant.participant(), CType<T>::Descriptor(),
                                       spec.name.c_str(), nullptr, nullptr),
                      fmt::format("create_topic {}", spec.name), participant.config().security);
}

template <class T>
CycloneWriter<T>::CycloneWriter(CycloneParticipant& participant, const TopicSpec& spec)
    : topic_name_(spec.name) {
  topic_ = CreateTopic<T>(participant, spec);
  Qos qos;
  ApplySpec(qos, spec, spec.writer_history, spec.writer_depth);
  dds_listener_t* listener = dds_create_listener(&matched_);
  dds_lset_publication_matched(listener, &CycloneWriter::OnMatched);
  writer_ = dds_create_writer(participant.publisher(), topic_, qos.get(), listener);
  dds_delete_listener(listener);
  if (writer_ < 0) {
    DeleteEntity(topic_, "topic " + topic_name_);
    CheckAllowed(writer_, fmt::format("create_writer on {}", spec.name),
                 participant.config().security);
  }
}

template <class T>
CycloneReader<T>::CycloneReader(CycloneParticipant& participant, const TopicSpec& spec)
    : topic_name_(spec.name) {
  topic_ = CreateTopic<T>(participant, spec);
  try {
    Qos qos;
    ApplySpec(qos, spec, spec.reader_history, spec.reader_depth);
    dds_listener_t* listener = dds_create_listener(&matched_);
    dds_lset_subscription_matched(listener, &CycloneReader::OnMatched);
    reader_ = dds_create_reader(participant.subscriber(), topic_, qos.get(), listener);
    dds_delete_listener(listener);
    CheckAllowed(reader_, fmt::format("create_reader on {}", spec.name),
                 participant.config().security);
    const dds_entity_t any_sample =
        Check(dds_create_readcondition(reader_, DDS_ANY_STATE), "create_readcondition");
    guard_ = Check(dds_create_guardcondition(participant.participant()), "create_guardcondition");
    waitset_ = Check(dds_create_waitset(participant.participant()), "create_waitset");
    Check(dds_waitset_attach(waitset_, any_sample, 0), "waitset_attach (read condition)");
    Check(dds_waitset_attach(waitset_, guard_, 1), "waitset_attach (guard condition)");
  } catch (...) {
    DeleteEntity(waitset_, "waitset");
    DeleteEntity(guard_, "guard condition");
    DeleteEntity(reader_, "reader");
    DeleteEntity(topic_, "topic");
    throw;
  }
  // The callback may run after this reader is gone; a deleted handle is then a harmless error.
  shutdown_callback_ =
      common::AddShutdownCallback([guard = guard_] { dds_set_guardcondition(guard, true); });
}

}  // namespace

std::unique_ptr<ParticipantImpl> CreateCycloneParticipant(const TransportConfig& config) {
  return std::make_unique<CycloneParticipant>(config);
}

}  // namespace flam::transport::detail
