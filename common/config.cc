#include "common/config.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace flam::common::config_internal {
namespace {

std::string Quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

}  // namespace

bool ParseBool(std::string_view key, std::string_view text) {
  if (text == "true" || text == "True" || text == "yes" || text == "on" || text == "1") return true;
  if (text == "false" || text == "False" || text == "no" || text == "off" || text == "0")
    return false;
  throw ConfigError("config key '" + std::string(key) + "': value " + Quoted(text) +
                    " is not a boolean; allowed are true/false");
}

int64_t ParseInt(std::string_view key, std::string_view text, int64_t lo, int64_t hi) {
  int64_t value = 0;
  const auto* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range ||
      (ec == std::errc() && ptr == end && (value < lo || value > hi))) {
    throw ConfigError("config key '" + std::string(key) + "': value " + Quoted(text) +
                      " does not fit; allowed is [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
  }
  if (ec != std::errc() || ptr != end) {
    throw ConfigError("config key '" + std::string(key) + "': value " + Quoted(text) +
                      " is not an integer");
  }
  return value;
}

uint64_t ParseUint(std::string_view key, std::string_view text, uint64_t hi) {
  if (!text.empty() && text.front() == '-') {
    throw ConfigError("config key '" + std::string(key) + "': value " + Quoted(text) +
                      " is negative; allowed is [0, " + std::to_string(hi) + "]");
  }
  uint64_t value = 0;
  const auto* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && ptr == end && value > hi)) {
    throw ConfigError("config key '" + std::string(key) + "': value " + Quoted(text) +
                      " does not fit; allowed is [0, " + std::to_string(hi) + "]");
  }
  if (ec != std::errc() || ptr != end) {
    throw ConfigError("config key '" + std::string(key) + "': value " + Quoted(text) +
                      " is not a non-negative integer");
  }
  return value;
}

double ParseDouble(std::string_view key, std::string_view text) {
  const std::string copy(text);
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  if (copy.empty() || end != copy.c_str() + copy.size()) {
    throw ConfigError("config key '" + std::string(key) + "': value " + Quoted(text) +
                      " is not a number");
  }
  if (!std::isfinite(value)) {
    throw ConfigError("config key '" + std::string(key) + "': value " + Quoted(text) +
                      " is not finite");
  }
  return value;
}

void CheckChoice(std::string_view key, const std::string& value,
                 std::initializer_list<std::string_view> allowed) {
  for (auto a : allowed) {
    if (a == value) return;
  }
  std::string list;
  for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
  throw ConfigError("config key '" + std::string(key) + "': value " + Quoted(value) +
                    " is not allowed; allowed are: " + list);
}

std::string JoinPath(std::string_view prefix, std::string_view key) {
  if (prefix.empty()) return std::string(key);
  return std::string(prefix) + "." + std::string(key);
}

YAML::Node LoadYamlFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError("config file '" + path + "' cannot be read");
  } catch (const YAML::Exception& e) {
    throw ConfigError("config file '" + path + "' is not valid YAML: " + e.what());
  }
}

YAML::Node LoadYamlString(const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(std::string("config text is not valid YAML: ") + e.what());
  }
}

void ThrowUnknownOverride(std::string_view assignment, const std::vector<std::string>& known) {
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw ConfigError("config override '" + std::string(assignment) +
                    "' names no known key; known keys are: " + list);
}

std::pair<std::string, std::string> SplitAssignment(std::string_view assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ConfigError("config override '" + std::string(assignment) +
                      "' must have the form key=value");
  }
  return {std::string(assignment.substr(0, eq)), std::string(assignment.substr(eq + 1))};
}

}  // namespace flam::common::config_internal

namespace flam::common {

void YamlLoader::Finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      throw ConfigError("config section '" + (path_.empty() ? std::string("<root>") : path_) +
                        "' has a key that is not a plain name (line " +
                        std::to_string(kv.first.Mark().line + 1) + ")");
    }
    const std::string key = kv.first.Scalar();
    if (claimed_.count(key)) continue;
    std::string list;
    for (const auto& k : claimed_) list += (list.empty() ? "" : ", ") + k;
    throw ConfigError("unknown config key '" + config_internal::JoinPath(path_, key) +
                      "'; known keys here are: " + list);
  }
}

std::string YamlDumper::Quote(const std::string& s) {
  if (s.empty()) return "\"\"";
  bool plain = true;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ||
          c == '/' || c == '+')) {
      plain = false;
    }
  }
  if (plain) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace flam::common
