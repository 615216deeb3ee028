#include "common/metrics.h"

#include <arpa/inet.h>

#if FLAM_METRICS_HTTP
#include <httplib.h>
#endif

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace flam::common {
namespace {

bool ValidName(const std::string& name) {
  if (name.empty()) return false;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':';
    if (!alpha && !(i > 0 && c >= '0' && c <= '9')) return false;
  }
  return true;
}

std::string EscapeLabel(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

std::string LabelText(const MetricsRegistry::Labels& labels) {
  if (labels.empty()) return "";
  std::string out = "{";
  for (size_t i = 0; i < labels.size(); ++i) {
    out += (i ? "," : "") + labels[i].first + "=\"" + EscapeLabel(labels[i].second) + "\"";
  }
  return out + "}";
}

std::string FormatValue(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

}  // namespace

double RateMeter::Update(uint64_t total, double now_s) {
  samples_.emplace_back(now_s, total);
  while (samples_.size() > 2 && now_s - samples_[1].first >= window_)
    samples_.erase(samples_.begin());
  if (samples_.size() < 2) return 0.0;
  const double dt = now_s - samples_.front().first;
  if (dt <= 0) return 0.0;
  return static_cast<double>(total - samples_.front().second) / dt;
}

Counter& MetricsRegistry::GetCounter(const std::string& name, const std::string& help,
                                     const Labels& labels) {
  if (!ValidName(name)) throw std::invalid_argument("invalid metric name '" + name + "'");
  std::lock_guard lock(mu_);
  Family& f = families_[name];
  if (f.help.empty()) f.help = help;
  if (!f.gauges.empty()) throw std::invalid_argument("metric '" + name + "' is already a gauge");
  f.is_counter = true;
  auto& slot = f.counters[labels];
  if (!slot) slot = std::make_unique<Counter>();
  return *slot;
}

Gauge& MetricsRegistry::GetGauge(const std::string& name, const std::string& help,
                                 const Labels& labels) {
  if (!ValidName(name)) throw std::invalid_argument("invalid metric name '" + name + "'");
  std::lock_guard lock(mu_);
  Family& f = families_[name];
  if (f.help.empty()) f.help = help;
  if (!f.counters.empty())
    throw std::invalid_argument("metric '" + name + "' is already a counter");
  f.is_counter = false;
  auto& slot = f.gauges[labels];
  if (!slot) slot = std::make_unique<Gauge>();
  return *slot;
}

std::string MetricsRegistry::RenderPrometheus() const {
  std::lock_guard lock(mu_);
  std::string out;
  for (const auto& [name, f] : families_) {
    out += "# HELP " + name + " " + f.help + "\n";
    out += "# TYPE " + name + (f.is_counter ? " counter\n" : " gauge\n");
    for (const auto& [labels, c] : f.counters) {
      out += name + LabelText(labels) + " " + std::to_string(c->Value()) + "\n";
    }
    for (const auto& [labels, g] : f.gauges) {
      out += name + LabelText(labels) + " " + FormatValue(g->Value()) + "\n";
    }
  }
  return out;
}

std::vector<std::pair<std::string, double>> MetricsRegistry::Snapshot() const {
  std::lock_guard lock(mu_);
  std::vector<std::pair<std::string, double>> out;
  auto flat = [](const std::string& name, const Labels& labels) {
    std::string s = name;
    for (const auto& [k, v] : labels) s += "." + v;
    return s;
  };
  for (const auto& [name, f] : families_) {
    for (const auto& [labels, c] : f.counters)
      out.emplace_back(flat(name, labels), static_cast<double>(c->Value()));
    for (const auto& [labels, g] : f.gauges) out.emplace_back(flat(name, labels), g->Value());
  }
  return out;
}

#if FLAM_METRICS_HTTP
struct MetricsServer::Impl {
  httplib::Server server;
  std::thread thread;
};

MetricsServer::MetricsServer(const MetricsRegistry& registry, int port,
                             const std::string& bind_address)
    : registry_(registry), impl_(std::make_unique<Impl>()) {
  in_addr parsed{};
  if (inet_pton(AF_INET, bind_address.c_str(), &parsed) != 1) {
    throw std::runtime_error("metrics: bind address '" + bind_address + "' is not an IPv4 address");
  }
  httplib::Server& s = impl_->server;
  // One worker thread: a scrape is one small text; httplib's default pool would add a thread per
  // core to every process.
  s.new_task_queue = [] { return new httplib::ThreadPool(1); };
  s.set_read_timeout(1, 0);
  s.set_write_timeout(1, 0);
  s.set_keep_alive_max_count(1);
  const auto serve = [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(registry_.RenderPrometheus(), "text/plain; version=0.0.4");
  };
  s.Get("/metrics", serve);
  s.Get("/", serve);
  s.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (res.status == 404) res.set_content("only GET /metrics is served\n", "text/plain");
  });
  port_ = port == 0 ? s.bind_to_any_port(bind_address)
                    : (s.bind_to_port(bind_address, port) ? port : -1);
  if (port_ < 0) {
    throw std::runtime_error("metrics: cannot listen on " + bind_address + ":" +
                             std::to_string(port) + ": " + std::strerror(errno));
  }
  impl_->thread = std::thread([this] { impl_->server.listen_after_bind(); });
}

MetricsServer::~MetricsServer() {
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

#else
struct MetricsServer::Impl {};

MetricsServer::MetricsServer(const MetricsRegistry& registry, int port,
                             const std::string& bind_address)
    : registry_(registry) {
  throw std::runtime_error(
      "metrics: this build has no HTTP endpoint (configured with "
      "-DFLAM_METRICS_HTTP=OFF); leave --metrics-port unset");
}

MetricsServer::~MetricsServer() = default;
#endif

}  // namespace flam::common
