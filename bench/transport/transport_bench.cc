#include "bench/transport/transport_bench.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>

#include "common/config.h"
#include "common/log.h"
#include "common/statistics.h"
#include "transport/cyclone/config_xml.h"
#include "transport/cyclone/convert.h"
#include "transport/fastdds/flow_controller_backoff.h"
#include "transport/host_network.h"
#include "transport/transport.h"
#include "transport/validation.h"

namespace flam::bench {
namespace {

using common::Median;
using common::Percentile;
using namespace std::chrono_literals;
using transport::Participant;
using transport::TransportConfig;
using Json = nlohmann::json;
using SteadyClock = std::chrono::steady_clock;

constexpr uint32_t kSteps = 145;             // l_s
constexpr uint32_t kObsDim = 210;            // ~150 KB per segment (docs/transport.md §9)
constexpr uint32_t kActionDim = 19;          // h1
constexpr size_t kWeightFloats = 5'000'000;  // 20 MB
constexpr auto kIdleEnd = 10s;               // a subscriber gives up after this long without data
// Targets (docs/transport.md): per pair, the median of the interleaved runs.
constexpr double kMinRateRatio = 0.9;    // samples/s over ddsperf's
constexpr double kMaxCpuRatio = 1.5;     // CPU per sample over ddsperf's
constexpr double kWeightsP50Ms = 300;    // 20 MB weights, write to take
constexpr double kMaxDecodeRatio = 2.0;  // a reader's own CPU per segment over a copy of its bytes
// segment_index of the publisher's last segment: the subscriber stops there (not counted).
constexpr uint32_t kEndMarker = 0xFFFFFFFFu;

uint64_t RealtimeNs() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1'000'000'000ull + static_cast<uint64_t>(ts.tv_nsec);
}

double Seconds(SteadyClock::duration d) { return std::chrono::duration<double>(d).count(); }

msg::TrajectorySegment FullSegment() {
  msg::TrajectorySegment s;
  s.actor_id(1);
  s.header().task_id("h1-walk-v0");
  s.n_steps(kSteps);
  s.obs_dim(kObsDim);
  s.action_dim(kActionDim);
  s.pose_dim(msg::kRobotPoseDim);
  s.obs().assign(size_t{kSteps + 1} * kObsDim, 0.25f);
  s.action().assign(size_t{kSteps} * kActionDim, -0.5f);
  s.task_reward().assign(kSteps, 1.0f);
  s.pose().assign(size_t{kSteps + 1} * msg::kRobotPoseDim, 0.125f);
  return s;
}

// Serialized size of a full segment on the wire (CDR payload + 4-byte encapsulation header).
size_t SegmentWireBytes() {
  return msg::TrajectorySegment::getCdrSerializedSize(FullSegment()) + 4;
}

msg::PolicyWeights LargeWeights() {
  msg::PolicyWeights w;
  w.header().task_id("h1-walk-v0");
  w.model_spec("{}");
  w.tensor_numel({static_cast<uint32_t>(kWeightFloats)});
  w.data().resize(kWeightFloats);
  for (size_t i = 0; i < kWeightFloats; ++i) w.data()[i] = static_cast<float>(i % 1000) * 1e-3f;
  return w;
}

void Say(const std::string& line) {
  std::fputs((line + "\n").c_str(), stdout);
  std::fflush(stdout);
}

TransportConfig BenchConfig(const std::string& dds, int domain, const std::string& run,
                            int heartbeat_ms, bool shared_memory = false) {
  TransportConfig config;
  config.shared_memory = shared_memory;
  config.dds = dds;
  config.domain = domain;
  config.run = run;
  config.heartbeat_ms = heartbeat_ms;
  return config;
}

double SelfCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
}

// CPU seconds (user + system) of every child process reaped so far. The difference around one
// measurement is the CPU its publisher and subscriber used: a cost per sample that, unlike a rate,
// does not depend on how much of the shared host the processes got.
double ReapedChildrenCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

// ---- child roles
// ----------------------------------------------------------------------------------

int PublishSegments(const TransportConfig& config, double seconds) {
  auto p = Participant::Create(config);
  transport::Writer<msg::TrajectorySegment> writer(p);
  if (!writer.WaitForReaders(1, 60s)) throw std::runtime_error("no subscriber matched");
  auto s = FullSegment();
  uint64_t written = 0;
  uint64_t retries = 0;
  const double cpu_start = SelfCpuSeconds();
  const auto end = SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                            std::chrono::duration<double>(seconds));
  for (uint32_t i = 0; SteadyClock::now() < end; ++i) {
    s.header().segment_index(i);
    while (!writer.Write(s)) ++retries;
    ++written;
  }
  const double loop_cpu = SelfCpuSeconds() - cpu_start;
  s.header().segment_index(kEndMarker);
  while (!writer.Write(s)) ++retries;
  writer.WaitForAcknowledgments(60s);
  Say(Json{{"written", written},
           {"back_pressure_retries", retries},
           {"flow_controller_backoffs", transport::fastdds::FlowControllerBackoffs()},
           {"cpu_s", SelfCpuSeconds()},
           {"write_loop_cpu_s", loop_cpu},
           {"cpu_us_per_sample", written > 0 ? loop_cpu * 1e6 / static_cast<double>(written) : 0}}
          .dump());
  return 0;
}

int SubscribeSegments(const TransportConfig& config) {
  auto p = Participant::Create(config);
  transport::Reader<msg::TrajectorySegment> reader(p);
  Say("ready");
  std::vector<msg::TrajectorySegment> got;
  std::vector<double> arrival_s;   // steady seconds since the first sample
  std::vector<double> latency_ms;  // one-way
  // CPU from the first sample after the warm-up to the last one, and the samples in between.
  double window_cpu_start = -1;
  double window_cpu_end = 0;
  uint64_t window_samples = 0;
  uint64_t first_seq = 0;
  uint64_t last_seq = 0;
  uint64_t bytes = 0;
  const size_t wire = SegmentWireBytes();
  SteadyClock::time_point first;
  const auto give_up = SteadyClock::now() + 120s;
  bool end = false;
  while (!end && SteadyClock::now() < give_up) {
    got.clear();
    // At most a reader's history per call, as the learner and the reward service take: a call
    // that took everything available would never return while the writer outpaces it, and its
    // batch's arrival time would be late for every sample in it.
    if (reader.Take(got, arrival_s.empty() ? 60s : kIdleEnd, transport::kSegmentHistory) == 0) {
      break;
    }
    const auto now = SteadyClock::now();
    const uint64_t now_ns = RealtimeNs();
    for (const auto& s : got) {
      if (s.header().segment_index() == kEndMarker) {
        end = true;
        break;
      }
      if (arrival_s.empty()) {
        first = now;
        first_seq = s.header().seq();
      }
      arrival_s.push_back(Seconds(now - first));
      if (arrival_s.back() >= 1.0) {
        if (window_cpu_start < 0) {
          window_cpu_start = SelfCpuSeconds();
        } else {
          ++window_samples;
        }
      }
      latency_ms.push_back(static_cast<double>(now_ns - s.header().send_time_ns()) * 1e-6);
      last_seq = s.header().seq();
      bytes += wire;
    }
    if (window_cpu_start >= 0) window_cpu_end = SelfCpuSeconds();
  }
  const double window_cpu = window_cpu_start >= 0 ? window_cpu_end - window_cpu_start : 0;
  // Rate after a 1 s warm-up (discovery, first-touch allocation), like ddsperf's per-second lines.
  const auto warm = std::lower_bound(arrival_s.begin(), arrival_s.end(), 1.0);
  const size_t n_warm = static_cast<size_t>(arrival_s.end() - warm);
  const double window = arrival_s.empty() ? 0.0 : arrival_s.back() - 1.0;
  const double rate = (n_warm > 1 && window > 0) ? static_cast<double>(n_warm - 1) / window : 0.0;
  const uint64_t expected = arrival_s.empty() ? 0 : last_seq - first_seq + 1;
  Say(Json{{"received", arrival_s.size()},
           {"lost", expected - arrival_s.size()},
           {"saw_end", end},
           {"samples_per_s", rate},
           {"MB_per_s", rate * static_cast<double>(wire) / 1e6},
           {"latency_ms_p50", Percentile(latency_ms, 0.5)},
           {"latency_ms_p99", Percentile(latency_ms, 0.99)},
           {"rejected", reader.Rejections().Total()},
           {"subscriber_cpu_s", SelfCpuSeconds()},
           {"window_cpu_s", window_cpu},
           {"window_samples", window_samples},
           {"cpu_us_per_sample",
            window_samples > 0 ? window_cpu * 1e6 / static_cast<double>(window_samples) : 0},
           {"bytes", bytes}}
          .dump());
  return 0;
}

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// What a reader's own code costs per full segment, without DDS: deserializing the CDR into the
// message class (the Cyclone reader's FromCdr; Fast DDS's type support calls the same generated
// code), fresh samples, a reader history at a time, as a reader takes them, and validating
// it, against copying the same bytes into fresh memory, the least a reader that hands out owned
// samples must do. In a process with a participant, so that its memory settings are a reader's.
int MeasureDecode(const TransportConfig& config) {
  auto p = Participant::Create(config);
  auto segment = FullSegment();
  segment.header().format_version(msg::kFormatVersion);  // as Writer::Write stamps it
  std::vector<char> cdr(SegmentWireBytes());
  {
    eprosima::fastcdr::FastBuffer buffer(cdr.data(), cdr.size());
    eprosima::fastcdr::Cdr out(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    out.serialize_encapsulation();
    segment.serialize(out);
  }
  const transport::SampleLimits limits;
  const size_t batch = transport::kSegmentHistory;
  std::vector<msg::TrajectorySegment> got;
  std::vector<std::vector<char>> copies;
  std::vector<double> deserialize_us;
  std::vector<double> validate_us;
  std::vector<double> copy_us;
  if (auto r = transport::Validate(segment, limits)) {
    throw std::runtime_error("the benchmark's own segment fails validation: " + r->detail);
  }
  uint64_t rejected = 0;
  for (int round = 0; round < 60; ++round) {
    got.clear();
    const double t0 = ThreadCpuSeconds();
    for (size_t i = 0; i < batch; ++i) {
      if (auto error = transport::cyclone::FromCdr(cdr, got.emplace_back())) {
        throw std::runtime_error("the benchmark's own segment: " + *error);
      }
    }
    const double t1 = ThreadCpuSeconds();
    for (const auto& s : got) rejected += transport::Validate(s, limits).has_value() ? 1 : 0;
    const double t2 = ThreadCpuSeconds();
    copies.clear();
    for (size_t i = 0; i < batch; ++i) copies.emplace_back(cdr.begin(), cdr.end());
    const double t3 = ThreadCpuSeconds();
    if (round < 10) continue;  // warm-up: first touch of the heap
    const double per = 1e6 / static_cast<double>(batch);
    deserialize_us.push_back((t1 - t0) * per);
    validate_us.push_back((t2 - t1) * per);
    copy_us.push_back((t3 - t2) * per);
  }
  if (rejected > 0) throw std::runtime_error("the benchmark's own segment fails validation");
  const double ours = Median(deserialize_us) + Median(validate_us);
  Say(Json{{"segment_bytes", cdr.size()},
           {"deserialize_us", Median(deserialize_us)},
           {"validate_us", Median(validate_us)},
           {"copy_us", Median(copy_us)},
           {"ratio_to_copy", ours / Median(copy_us)},
           {"target", fmt::format("deserialize + validate <= {} x the copy", kMaxDecodeRatio)},
           {"meets_target", ours <= kMaxDecodeRatio * Median(copy_us)}}
          .dump());
  return 0;
}

int PublishWeights(const TransportConfig& config, int count) {
  auto p = Participant::Create(config);
  transport::Writer<msg::PolicyWeights> writer(p);
  if (!writer.WaitForReaders(1, 60s)) throw std::runtime_error("no subscriber matched");
  auto w = LargeWeights();
  int unacked = 0;
  for (int v = 1; v <= count; ++v) {
    w.header().policy_version(static_cast<uint32_t>(v));
    if (!writer.Write(w)) throw std::runtime_error("weights write hit back-pressure");
    if (!writer.WaitForAcknowledgments(30s)) ++unacked;
  }
  Say(Json{{"written", count}, {"unacknowledged_within_30s", unacked}}.dump());
  return 0;
}

int SubscribeWeights(const TransportConfig& config, int count) {
  auto p = Participant::Create(config);
  // The production QoS, except that the reader keeps every version: with keep-last 1 a version
  // that arrives while the previous one is still being taken replaces it, which is right for an
  // actor but would drop samples from this measurement. Delivery itself is unchanged.
  transport::TopicSpec spec = transport::WeightsTopic();
  spec.reader_depth = count;
  transport::Reader<msg::PolicyWeights> reader(p, spec);
  Say("ready");
  std::vector<msg::PolicyWeights> got;
  std::vector<double> delivery_ms;
  std::vector<uint32_t> versions;
  const auto give_up = SteadyClock::now() + 120s;
  while (static_cast<int>(versions.size()) < count && SteadyClock::now() < give_up) {
    got.clear();
    if (reader.Take(got, versions.empty() ? 60s : 30s) == 0) break;
    const uint64_t now_ns = RealtimeNs();
    for (const auto& w : got) {
      delivery_ms.push_back(static_cast<double>(now_ns - w.header().send_time_ns()) * 1e-6);
      versions.push_back(w.header().policy_version());
    }
  }
  Say(Json{{"received", versions.size()},
           {"bytes", msg::PolicyWeights::getCdrSerializedSize(LargeWeights()) + 4},
           {"delivery_ms", delivery_ms},
           {"delivery_ms_p50", Percentile(delivery_ms, 0.5)},
           {"delivery_ms_max", Percentile(delivery_ms, 1.0)},
           {"versions", versions}}
          .dump());
  return 0;
}

// ---- orchestration
// --------------------------------------------------------------------------------

// A child process whose stdout is read line by line (popen; arguments are our own, shell-safe).
class Child {
 public:
  explicit Child(const std::string& command) : pipe_(popen(command.c_str(), "r")) {
    if (pipe_ == nullptr) throw std::runtime_error("cannot start: " + command);
  }
  ~Child() {
    if (pipe_ != nullptr) pclose(pipe_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  // The next line, or nullopt at EOF (the child's own deadlines bound the wait).
  std::optional<std::string> Line() {
    char buf[1 << 16];
    if (std::fgets(buf, sizeof buf, pipe_) == nullptr) return std::nullopt;
    std::string line(buf);
    if (!line.empty() && line.back() == '\n') line.pop_back();
    return line;
  }
  // The last line before EOF, and the exit status.
  std::pair<std::string, int> Finish() {
    std::string last;
    while (auto line = Line()) last = *line;
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    return {last, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
  }

 private:
  FILE* pipe_;
};

using Settings = TransportBenchSettings;

// Runs `script` with bash; throws naming `what` unless it exits 0. Returns its stdout.
std::string Bash(const std::string& script, const std::string& what) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / fmt::format("flam-bench-pki-{}.sh", getpid());
  std::ofstream(file) << script;
  FILE* pipe = popen(fmt::format("bash '{}'", file.string()).c_str(), "r");
  std::string out;
  char buf[4096];
  while (pipe != nullptr && std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  const int status = pipe == nullptr ? -1 : pclose(pipe);
  std::filesystem::remove(file);
  if (status != 0) throw std::runtime_error("--security: " + what + " failed");
  return out;
}

// The --set flags of process `name` (role `role`, vendor `dds`) of run `run` with protection
// `mode`, issued into the benchmark's PKI folder of that mode as deploy/flam issues them.
std::string SecurityFlags(const Settings& settings, const std::string& mode,
                          const std::string& name, const std::string& role, const std::string& dds,
                          const std::string& run) {
  if (mode == "none") return "";
  const auto bin = std::filesystem::read_symlink("/proc/self/exe").parent_path();
  const std::string out =
      Bash(fmt::format(
               "set -e\nsource '{pki}'\nFLAM_SECURITY_TOOL='{tool}'\n"
               "PKI_DOC_FLAGS=(--run '{run}' --domain {domain} --set "
               "transport.security.discovery={mode} --set transport.security.liveliness={mode} "
               "--set transport.security.data={mode})\n"
               "pki_init '{dir}' '{run}' 2\npki_issue '{dir}' '{name}' {role} {dds} 2\n"
               "pki_flags '{dir}' '{name}'\n",
               fmt::arg("pki", FLAM_PKI_SCRIPT), fmt::arg("tool", (bin / "flam-security").string()),
               fmt::arg("run", run), fmt::arg("domain", settings.domain),
               fmt::arg("dir", (settings.security_dir / mode).string()), fmt::arg("mode", mode),
               fmt::arg("name", name), fmt::arg("role", role), fmt::arg("dds", dds)),
           "issuing the identity of " + name);
  // Lines "--set" and "key=value": paths of our own temporary folder, shell-safe.
  std::string flags;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) flags += " '" + line + "'";
  }
  return flags;
}

// The subscriber's and the publisher's core when the benchmark pins them (Settings::pin).
constexpr int kSubscriberCore = 1;
constexpr int kPublisherCore = 0;

// "taskset -c CORE " when `pin`, else nothing: what starts a process on that core alone (its
// threads inherit it).
std::string PinPrefix(bool pin, int core) {
  return pin ? fmt::format("taskset -c {} ", core) : std::string();
}

std::string SelfCommand(const std::string& role, const std::string& dds, const Settings& settings,
                        const std::string& run, const std::string& extra, int core = -1) {
  return fmt::format(
      "{}{} --role {} --dds {} --domain {} --heartbeat-ms {} --run {} {} {} {} {} {} {}",
      PinPrefix(settings.pin && core >= 0, core),
      std::filesystem::read_symlink("/proc/self/exe").string(), role, dds, settings.domain,
      settings.heartbeat_ms, run, settings.shared_memory ? "--shared-memory" : "",
      settings.heartbeat_piggyback ? "" : "--set transport.heartbeat_piggyback=false",
      settings.thread_id_cache ? "" : "--set transport.thread_id_cache=false",
      settings.send_timeout_shortcut ? "" : "--set transport.send_timeout_shortcut=false",
      settings.flow_controller_backoff ? "" : "--set transport.flow_controller_backoff=false",
      extra);
}

Json RunPair(const std::string& kind, const std::string& writer, const std::string& reader,
             const std::string& mode, const Settings& settings, const std::string& extra) {
  static int runs = 0;
  const std::string run =
      fmt::format("bench-{}-{}-{}-{}-{}", kind, writer, reader, getpid(), ++runs);
  // Roles as in a run: segments go from an actor to a reward service, weights from the learner to
  // an actor.
  const bool segments = kind == "segments";
  const std::string sub_flags =
      SecurityFlags(settings, mode, run + "-sub", segments ? "reward" : "actor", reader, run);
  const std::string pub_flags =
      SecurityFlags(settings, mode, run + "-pub", segments ? "actor" : "learner", writer, run);
  const double cpu_before = ReapedChildrenCpuSeconds();
  Child sub(SelfCommand("sub-" + kind, reader, settings, run, extra + sub_flags, kSubscriberCore));
  if (sub.Line() != "ready") throw std::runtime_error("subscriber did not start");
  Child pub(SelfCommand("pub-" + kind, writer, settings, run, extra + pub_flags, kPublisherCore));
  auto [pub_line, pub_status] = pub.Finish();
  auto [sub_line, sub_status] = sub.Finish();
  if (pub_status != 0 || sub_status != 0) {
    throw std::runtime_error(fmt::format("{} {} -> {}: publisher exit {}, subscriber exit {}", kind,
                                         writer, reader, pub_status, sub_status));
  }
  Json result = Json::parse(sub_line);
  result["publisher"] = Json::parse(pub_line);
  result["cpu_s"] = ReapedChildrenCpuSeconds() - cpu_before;  // everything, start-up included
  if (kind == "segments") {
    // Steady state: the publisher's write loop and the subscriber's window, per sample each.
    result["subscriber_cpu_us_per_sample"] = result["cpu_us_per_sample"];
    result["publisher_cpu_us_per_sample"] = result["publisher"]["cpu_us_per_sample"];
    result["cpu_us_per_sample"] = result["subscriber_cpu_us_per_sample"].get<double>() +
                                  result["publisher_cpu_us_per_sample"].get<double>();
  }
  result["writer"] = writer;
  result["reader"] = reader;
  result["security"] = mode;
  return result;
}

// CPU seconds (user + system) process `pid` has used so far, or nullopt once it is gone.
std::optional<double> ProcessCpuSeconds(int pid) {
  std::ifstream in(fmt::format("/proc/{}/stat", pid));
  std::string stat;
  if (!std::getline(in, stat)) return std::nullopt;
  // Fields after the command name (which may hold spaces) in parentheses; utime, stime are the
  // 14th and 15th of the line.
  std::istringstream rest(stat.substr(stat.rfind(')') + 2));
  std::string field;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) utime = std::stod(field);
    if (i == 15) stime = std::stod(field);
  }
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// Runs ddsperf sub + pub (two processes) with `config_xml`. Like the project's pairs it measures
// steady state only: from the subscriber's second per-second report with data (the first holds
// discovery and warm-up) to its last report of a full second of publishing (the reports after the
// publisher stopped would count idle seconds), the samples per second and the CPU per sample of
// both processes over that window, read from /proc at each report.
Json RunDdsperf(const std::string& config_xml, int domain, size_t size, double seconds, bool pin) {
  const auto xml_path =
      std::filesystem::temp_directory_path() / fmt::format("flam-bench-ddsperf-{}.xml", getpid());
  std::ofstream(xml_path) << config_xml;
  const std::string env = fmt::format("CYCLONEDDS_URI=file://{}", xml_path.string());
  const int duration = static_cast<int>(seconds + 1.5);
  // "echo $$; exec": the first line is the pid of the shell that becomes ddsperf.
  const auto start = [&](const std::string& args, int core) {
    auto child =
        std::make_unique<Child>(fmt::format("echo $$; exec {}env {} ddsperf -i {} -k all {} 2>&1",
                                            PinPrefix(pin, core), env, domain, args));
    const auto pid_line = child->Line();
    if (!pid_line) throw std::runtime_error("ddsperf did not start");
    return std::pair(std::move(child), std::stoi(*pid_line));
  };
  auto [sub, sub_pid] = start(fmt::format("-D {} sub", duration + 2), kSubscriberCore);
  auto [pub, pub_pid] = start(fmt::format("-D {} pub size {}", duration, size), kPublisherCore);
  // "[pid] 2.001  size 150676 total 9254 lost 0 delta 3709 lost 0 rate 3.72 kS/s ..."
  const std::regex line_re(
      R"(\] ([0-9.]+)\s+size (\d+) total (\d+) lost (\d+) delta (\d+) lost (\d+) rate ([0-9.]+) kS/s)");
  struct Report {
    double t;
    uint64_t total;
    uint64_t delta;
    std::optional<double> sub_cpu, pub_cpu;
  };
  std::vector<Report> reports;
  uint64_t lost = 0;
  while (auto line = sub->Line()) {
    std::smatch m;
    if (std::regex_search(*line, m, line_re) && std::stoull(m[3]) > 0) {
      reports.push_back({std::stod(m[1]), std::stoull(m[3]), std::stoull(m[5]),
                         ProcessCpuSeconds(sub_pid), ProcessCpuSeconds(pub_pid)});
      lost = std::stoull(m[4]);
    }
  }
  pub->Finish();
  sub->Finish();
  std::filesystem::remove(xml_path);
  // Window [a, b]: a = the second report; b = the last report followed by one with data.
  double rate = 0.0;
  double cpu_us = 0.0;
  size_t b = 0;
  for (size_t i = 1; i + 1 < reports.size(); ++i) {
    if (reports[i + 1].delta > 0) b = i;
  }
  const size_t a = 1;
  if (b > a) {
    const auto& ra = reports[a];
    const auto& rb = reports[b];
    const auto samples = static_cast<double>(rb.total - ra.total);
    rate = samples / (rb.t - ra.t);
    if (ra.sub_cpu && rb.sub_cpu && ra.pub_cpu && rb.pub_cpu && samples > 0) {
      cpu_us = (*rb.sub_cpu - *ra.sub_cpu + *rb.pub_cpu - *ra.pub_cpu) * 1e6 / samples;
    }
  }
  return Json{{"samples_per_s", rate},
              {"MB_per_s", rate * static_cast<double>(size) / 1e6},
              {"received", reports.empty() ? 0 : reports.back().total},
              {"window_reports", b > a ? b - a : 0},
              {"cpu_us_per_sample", cpu_us},
              {"lost", lost},
              {"reports", reports.size()},
              {"command",
               fmt::format("ddsperf -i {} -k all sub / ddsperf -k all pub size {}", domain, size)}};
}

std::string PairKey(const std::pair<std::string, std::string>& pair, const std::string& mode) {
  return pair.first + "->" + pair.second + "/" + mode;
}

// Runs every pair `repeat` times, each run right after a ddsperf run; reports medians and every
// run.
int Orchestrate(const Settings& settings) {
  const size_t wire = SegmentWireBytes();
  Json out;
  out["host"] = {{"cpus", std::thread::hardware_concurrency()},
                 {"net.core.rmem_max", transport::ReadRmemMax().value_or(-1)},
                 {"net.core.wmem_max", transport::ReadWmemMax().value_or(-1)}};
  out["processes"] = "publisher and subscriber are separate processes on loopback";
  out["segment_wire_bytes"] = wire;
  out["seconds_per_run"] = settings.seconds;
  out["repeat"] = settings.repeat;
  out["heartbeat_ms"] = settings.heartbeat_ms;
  out["shared_memory"] = settings.shared_memory;
  out["heartbeat_piggyback"] = settings.heartbeat_piggyback;
  out["thread_id_cache"] = settings.thread_id_cache;
  out["send_timeout_shortcut"] = settings.send_timeout_shortcut;
  out["flow_controller_backoff"] = settings.flow_controller_backoff;
  out["pinned"] = settings.pin;
  out["security_modes"] = settings.security_modes;

  std::string xml;
  if (settings.ddsperf) {
    transport::cyclone::ConfigXmlOptions options;
    options.rmem_max = transport::ReadRmemMax();
    options.wmem_max = transport::ReadWmemMax();
    xml = transport::cyclone::MakeConfigXml(
        BenchConfig("cyclone", settings.domain, "ddsperf", settings.heartbeat_ms), options);
  }
  // Each pair's run follows a ddsperf run of its own, so that ddsperf and every pair sample the
  // same stretches of the shared host's load; each run's ratio to its neighbour is kept too.
  std::vector<double> ddsperf_rates;
  std::vector<double> ddsperf_cpu;
  std::map<std::string, std::vector<Json>> segment_runs;
  for (int rep = 0; rep < settings.repeat; ++rep) {
    for (const auto& pair : settings.pairs) {
      for (const auto& mode : settings.security_modes) {
        Json d;
        if (settings.ddsperf) {
          d = RunDdsperf(xml, settings.domain, wire, settings.seconds, settings.pin);
          ddsperf_rates.push_back(d["samples_per_s"].get<double>());
          ddsperf_cpu.push_back(d["cpu_us_per_sample"].get<double>());
          out["ddsperf"]["runs"].push_back(d);
        }
        Json r = RunPair("segments", pair.first, pair.second, mode, settings,
                         fmt::format("--seconds {}", settings.seconds));
        if (settings.ddsperf && d["samples_per_s"].get<double>() > 0) {
          r["ddsperf_samples_per_s"] = d["samples_per_s"];
          r["ratio_to_ddsperf"] =
              r["samples_per_s"].get<double>() / d["samples_per_s"].get<double>();
        }
        segment_runs[PairKey(pair, mode)].push_back(r);
      }
    }
  }
  if (settings.ddsperf) {
    out["ddsperf"]["samples_per_s"] = Median(ddsperf_rates);
    out["ddsperf"]["MB_per_s"] = Median(ddsperf_rates) * static_cast<double>(wire) / 1e6;
    out["ddsperf"]["cpu_us_per_sample"] = Median(ddsperf_cpu);
    out["ddsperf"]["config"] = xml;
  }
  std::map<std::string, Json> plain;  // pair -> its summary without security
  for (const auto& pair : settings.pairs) {
    for (const auto& mode : settings.security_modes) {
      const auto& runs = segment_runs[PairKey(pair, mode)];
      std::vector<double> rates;
      std::vector<double> cpu;
      uint64_t lost = 0;
      for (const auto& r : runs) {
        rates.push_back(r["samples_per_s"].get<double>());
        cpu.push_back(r.value("cpu_us_per_sample", 0.0));
        lost += r["lost"].get<uint64_t>();
      }
      Json summary{{"writer", pair.first},
                   {"reader", pair.second},
                   {"security", mode},
                   {"samples_per_s", Median(rates)},
                   {"MB_per_s", Median(rates) * static_cast<double>(wire) / 1e6},
                   {"cpu_us_per_sample", Median(cpu)},
                   {"lost_total", lost},
                   {"runs", runs}};
      if (settings.ddsperf) {
        // Our median over ddsperf's median over all of its runs. The per-run ratios (to the
        // ddsperf run just before each, kept in "runs") carry ddsperf's own run-to-run spread on
        // top of ours: its samples/s moved by +-15% and its CPU per sample by 2.5x (47-126 us)
        // between runs of one benchmark, ours by less than 5% (docs/transport.md §5).
        const double ratio = Median(rates) / Median(ddsperf_rates);
        const double cpu_ratio = Median(cpu) / Median(ddsperf_cpu);
        summary["ratio_to_ddsperf"] = ratio;
        summary["cpu_ratio_to_ddsperf"] = cpu_ratio;  // ours / ddsperf's CPU per sample
        summary["target"] = fmt::format(">= {} x ddsperf's samples/s, <= {} x its CPU per sample",
                                        kMinRateRatio, kMaxCpuRatio);
        summary["meets_target"] = ratio >= kMinRateRatio && cpu_ratio <= kMaxCpuRatio;
      }
      if (mode == "none") plain[PairKey(pair, "")] = summary;
      if (mode != "none" && plain.contains(PairKey(pair, ""))) {
        // The cost of security: this mode over the same pair without it, medians of one run.
        const Json& p = plain[PairKey(pair, "")];
        summary["samples_per_s_ratio_to_plain"] = Median(rates) / p["samples_per_s"].get<double>();
        summary["cpu_ratio_to_plain"] = Median(cpu) / p["cpu_us_per_sample"].get<double>();
      }
      out["segments"].push_back(summary);
    }
  }
  for (const auto& pair : settings.pairs) {
    double plain_p50 = 0.0;
    for (const auto& mode : settings.security_modes) {
      Json r = RunPair("weights", pair.first, pair.second, mode, settings,
                       fmt::format("--count {}", settings.weights));
      r["writer"] = pair.first;
      r["reader"] = pair.second;
      r["target"] = fmt::format("every sample, p50 < {} ms", kWeightsP50Ms);
      r["meets_target"] = r["delivery_ms_p50"].get<double>() < kWeightsP50Ms &&
                          r["received"].get<int>() == settings.weights;
      if (mode == "none") plain_p50 = r["delivery_ms_p50"].get<double>();
      if (mode != "none" && plain_p50 > 0) {
        r["p50_ratio_to_plain"] = r["delivery_ms_p50"].get<double>() / plain_p50;
      }
      out["weights"].push_back(r);
    }
  }
  {
    Child decode(SelfCommand("decode", "cyclone", settings, "bench-decode", ""));
    auto [line, status] = decode.Finish();
    if (status != 0) throw std::runtime_error(fmt::format("decode: exit {}", status));
    out["reader_decode"] = Json::parse(line);
  }
  std::fputs((out.dump(2) + "\n").c_str(), stdout);
  return 0;
}

}  // namespace

TransportConfig BenchTransportConfig(const std::string& dds, int domain, const std::string& run,
                                     int heartbeat_ms, bool shared_memory) {
  return BenchConfig(dds, domain, run, heartbeat_ms, shared_memory);
}

int RunTransportRole(const std::string& role, const TransportConfig& config, double seconds,
                     int count) {
  if (role == "pub-segments") return PublishSegments(config, seconds);
  if (role == "sub-segments") return SubscribeSegments(config);
  if (role == "pub-weights") return PublishWeights(config, count);
  if (role == "sub-weights") return SubscribeWeights(config, count);
  if (role == "decode") return MeasureDecode(config);
  throw std::runtime_error("unknown --role " + role);
}

int RunTransportBench(TransportBenchSettings settings) {
  if (settings.security_modes.size() > 1 && settings.security_dir.empty()) {
    settings.security_dir =
        std::filesystem::temp_directory_path() / fmt::format("flam-bench-security-{}", getpid());
    const int rc = Orchestrate(settings);
    std::filesystem::remove_all(settings.security_dir);
    return rc;
  }
  return Orchestrate(settings);
}

}  // namespace flam::bench
