// Typed, validated configuration shared by every process.
//
// A config is a plain struct with defaults and one member template that lists its fields:
//
//   struct PlannerConfig {
//     int horizon = 3;
//     std::string mode = "mppi";
//     template <class V> void Visit(V& v) {
//       v.Field("horizon", horizon, "planning horizon in steps", Range<int>{1, 64});
//       v.Choice("mode", mode, "how actions are chosen", {"mppi", "policy"});
//     }
//
// A process that reads one shared run file lists the sections other processes own with
// v.Ignore("learner"), so that only truly unknown keys are errors.
//   };
//
// The same Visit drives loading from YAML (unknown keys are errors), command-line overrides
// ("planner.horizon=5"), range validation, dumping back to YAML and the --help-config listing.
// Every error names the key, the offending value and what is allowed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace flam::common {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Inclusive bounds for a numeric field.
template <class T>
struct Range {
  T lo;
  T hi;
};

// A rule a field's value must follow beyond its type (a list syntax, ...): `check` throws
// ConfigError naming `key` when the value breaks it; `rule` is shown in the dumped help.
template <class T>
struct Check {
  void (*check)(std::string_view key, const T& value);
  std::string_view rule;
};

namespace config_internal {

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

// Strict scalar parsing: the whole text must be consumed; integers must fit the type.
// Throws ConfigError naming `key`.
bool ParseBool(std::string_view key, std::string_view text);
int64_t ParseInt(std::string_view key, std::string_view text, int64_t lo, int64_t hi);
uint64_t ParseUint(std::string_view key, std::string_view text, uint64_t hi);
double ParseDouble(std::string_view key, std::string_view text);

template <class T>
T ParseScalar(std::string_view key, std::string_view text) {
  if constexpr (std::is_same_v<T, bool>) {
    return ParseBool(key, text);
  } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
    return static_cast<T>(
        ParseInt(key, text, std::numeric_limits<T>::min(), std::numeric_limits<T>::max()));
  } else if constexpr (std::is_integral_v<T>) {
    return static_cast<T>(ParseUint(key, text, std::numeric_limits<T>::max()));
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(ParseDouble(key, text));
  } else {
    static_assert(std::is_same_v<T, std::string>, "unsupported config field type");
    return std::string(text);
  }
}

template <class T>
std::string FormatScalar(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return value;
  } else {
    std::ostringstream os;
    os.precision(std::is_same_v<T, float> ? 9 : 17);
    os << value;
    return os.str();
  }
}

template <class T>
void CheckRange(std::string_view key, const T& value, const Range<T>& range) {
  if (value < range.lo || value > range.hi) {
    throw ConfigError("config key '" + std::string(key) + "': value " + FormatScalar(value) +
                      " is out of range; allowed is [" + FormatScalar(range.lo) + ", " +
                      FormatScalar(range.hi) + "]");
  }
}

void CheckChoice(std::string_view key, const std::string& value,
                 std::initializer_list<std::string_view> allowed);

std::string JoinPath(std::string_view prefix, std::string_view key);

}  // namespace config_internal

// Reads fields from a YAML mapping; keys not claimed by any field are reported by Finish().
class YamlLoader {
 public:
  YamlLoader(const YAML::Node& node, std::string path) : node_(node), path_(std::move(path)) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) {
      throw ConfigError("config section '" + (path_.empty() ? std::string("<root>") : path_) +
                        "' must be a mapping of keys to values");
    }
  }

  template <class T>
  void Field(std::string_view key, T& value, std::string_view help) {
    Read(key, value);
  }
  template <class T>
  void Field(std::string_view key, T& value, std::string_view help, Range<T> range) {
    Read(key, value);
    config_internal::CheckRange(config_internal::JoinPath(path_, key), value, range);
  }
  template <class T>
  void Field(std::string_view key, T& value, std::string_view help, Check<T> rule) {
    Read(key, value);
    rule.check(config_internal::JoinPath(path_, key), value);
  }
  void Choice(std::string_view key, std::string& value, std::string_view help,
              std::initializer_list<std::string_view> allowed) {
    Read(key, value);
    config_internal::CheckChoice(config_internal::JoinPath(path_, key), value, allowed);
  }
  template <class S>
  void Section(std::string_view key, S& section) {
    claimed_.insert(std::string(key));
    YAML::Node child = node_ ? node_[std::string(key)] : YAML::Node();
    YamlLoader sub(child, config_internal::JoinPath(path_, key));
    section.Visit(sub);
    sub.Finish();
  }

  // Claims `key` without reading it: a section of the shared run file that another process owns.
  void Ignore(std::string_view key) { claimed_.insert(std::string(key)); }

  // Throws if the mapping has keys no field claimed (typos, stale keys).
  void Finish() const;

 private:
  template <class T>
  void Read(std::string_view key, T& value) {
    claimed_.insert(std::string(key));
    if (!node_ || !node_.IsMap()) return;
    YAML::Node child = node_[std::string(key)];
    if (!child) return;
    const std::string full = config_internal::JoinPath(path_, key);
    if constexpr (config_internal::IsVector<T>::value) {
      if (!child.IsSequence()) throw ConfigError("config key '" + full + "' must be a list");
      T parsed;
      for (const auto& item : child) {
        if (!item.IsScalar())
          throw ConfigError("config key '" + full + "' must be a list of scalars");
        parsed.push_back(config_internal::ParseScalar<typename T::value_type>(full, item.Scalar()));
      }
      value = std::move(parsed);
    } else {
      if (!child.IsScalar()) throw ConfigError("config key '" + full + "' must be a scalar value");
      value = config_internal::ParseScalar<T>(full, child.Scalar());
    }
  }

  YAML::Node node_;
  std::string path_;
  std::set<std::string> claimed_;
};

// Applies one "dotted.key=value" override; lists use commas ("dims=256,512").
class OverrideApplier {
 public:
  // An override of a section another process owns ("learner.steps=..." in an actor) is accepted
  // and does nothing here: the launcher passes one --set list to every process of a run.
  void Ignore(std::string_view key) {
    const std::string section = config_internal::JoinPath(prefix_, key);
    if (key_.size() > section.size() && key_.compare(0, section.size(), section) == 0 &&
        key_[section.size()] == '.') {
      matched_ = true;
    }
  }
  OverrideApplier(std::string_view key, std::string_view value) : key_(key), value_(value) {}

  template <class T>
  void Field(std::string_view key, T& value, std::string_view help) {
    Apply(key, value);
  }
  template <class T>
  void Field(std::string_view key, T& value, std::string_view help, Range<T> range) {
    if (Apply(key, value)) config_internal::CheckRange(key_, value, range);
  }
  template <class T>
  void Field(std::string_view key, T& value, std::string_view help, Check<T> rule) {
    if (Apply(key, value)) rule.check(key_, value);
  }
  void Choice(std::string_view key, std::string& value, std::string_view help,
              std::initializer_list<std::string_view> allowed) {
    if (Apply(key, value)) config_internal::CheckChoice(key_, value, allowed);
  }
  template <class S>
  void Section(std::string_view key, S& section) {
    const std::string saved = prefix_;
    prefix_ = config_internal::JoinPath(prefix_, key);
    section.Visit(*this);
    prefix_ = saved;
  }
  bool matched() const { return matched_; }
  const std::vector<std::string>& known_keys() const { return known_; }

 private:
  template <class T>
  bool Apply(std::string_view key, T& value) {
    const std::string full = config_internal::JoinPath(prefix_, key);
    known_.push_back(full);
    if (full != key_) return false;
    matched_ = true;
    if constexpr (config_internal::IsVector<T>::value) {
      T parsed;
      std::string_view rest = value_;
      while (!rest.empty()) {
        const size_t comma = rest.find(',');
        parsed.push_back(
            config_internal::ParseScalar<typename T::value_type>(full, rest.substr(0, comma)));
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
      }
      value = std::move(parsed);
    } else {
      value = config_internal::ParseScalar<T>(full, value_);
    }
    return true;
  }

  std::string key_;
  std::string value_;
  std::string prefix_;
  bool matched_ = false;
  std::vector<std::string> known_;
};

// Re-checks ranges and choices of every field (used after all overrides are applied).
class Validator {
 public:
  void Ignore(std::string_view) {}
  template <class T>
  void Field(std::string_view key, T& value, std::string_view help) {}
  template <class T>
  void Field(std::string_view key, T& value, std::string_view help, Range<T> range) {
    config_internal::CheckRange(config_internal::JoinPath(prefix_, key), value, range);
  }
  template <class T>
  void Field(std::string_view key, T& value, std::string_view help, Check<T> rule) {
    rule.check(config_internal::JoinPath(prefix_, key), value);
  }
  void Choice(std::string_view key, std::string& value, std::string_view help,
              std::initializer_list<std::string_view> allowed) {
    config_internal::CheckChoice(config_internal::JoinPath(prefix_, key), value, allowed);
  }
  template <class S>
  void Section(std::string_view key, S& section) {
    const std::string saved = prefix_;
    prefix_ = config_internal::JoinPath(prefix_, key);
    section.Visit(*this);
    prefix_ = saved;
  }

 private:
  std::string prefix_;
};

// Writes the current values as YAML; with `with_help`, each key gets its help text as a comment.
class YamlDumper {
 public:
  void Ignore(std::string_view) {}
  explicit YamlDumper(bool with_help = false) : with_help_(with_help) {}

  template <class T>
  void Field(std::string_view key, T& value, std::string_view help) {
    Emit(key, value, help, "");
  }
  template <class T>
  void Field(std::string_view key, T& value, std::string_view help, Range<T> range) {
    Emit(key, value, help,
         " [" + config_internal::FormatScalar(range.lo) + ", " +
             config_internal::FormatScalar(range.hi) + "]");
  }
  template <class T>
  void Field(std::string_view key, T& value, std::string_view help, Check<T> rule) {
    Emit(key, value, help, " (" + std::string(rule.rule) + ")");
  }
  void Choice(std::string_view key, std::string& value, std::string_view help,
              std::initializer_list<std::string_view> allowed) {
    std::string choices = " {";
    for (auto a : allowed) choices += std::string(a) + (a == *(allowed.end() - 1) ? "" : "|");
    Emit(key, value, help, choices + "}");
  }
  template <class S>
  void Section(std::string_view key, S& section) {
    out_ << std::string(indent_, ' ') << key << ":\n";
    indent_ += 2;
    section.Visit(*this);
    indent_ -= 2;
  }
  std::string str() const { return out_.str(); }

 private:
  template <class T>
  void Emit(std::string_view key, const T& value, std::string_view help, const std::string& extra) {
    out_ << std::string(indent_, ' ') << key << ": ";
    if constexpr (config_internal::IsVector<T>::value) {
      out_ << "[";
      for (size_t i = 0; i < value.size(); ++i) {
        out_ << (i ? ", " : "") << Quote(config_internal::FormatScalar(value[i]));
      }
      out_ << "]";
    } else {
      out_ << Quote(config_internal::FormatScalar(value));
    }
    if (with_help_) out_ << "  # " << help << extra;
    out_ << "\n";
  }
  static std::string Quote(const std::string& s);

  bool with_help_;
  int indent_ = 0;
  std::ostringstream out_;
};

// Loads `cfg` from a YAML file (empty path: keep defaults), then applies "key=value" overrides in
// order, then validates everything. Throws ConfigError with a message naming the problem.
template <class C>
void LoadConfig(C& cfg, const std::string& yaml_path, const std::vector<std::string>& overrides);

// Same, from YAML text (for tests and for configs embedded in files).
template <class C>
void LoadConfigFromString(C& cfg, const std::string& yaml_text,
                          const std::vector<std::string>& overrides = {});

// Applies one "dotted.key=value" override; throws listing the known keys when none matches.
template <class C>
void ApplyOverride(C& cfg, std::string_view assignment);

template <class C>
std::string DumpConfig(C& cfg, bool with_help = false) {
  YamlDumper dumper(with_help);
  cfg.Visit(dumper);
  return dumper.str();
}

namespace config_internal {
YAML::Node LoadYamlFile(const std::string& path);
YAML::Node LoadYamlString(const std::string& text);
[[noreturn]] void ThrowUnknownOverride(std::string_view assignment,
                                       const std::vector<std::string>& known);
std::pair<std::string, std::string> SplitAssignment(std::string_view assignment);
}  // namespace config_internal

template <class C>
void ApplyOverride(C& cfg, std::string_view assignment) {
  auto [key, value] = config_internal::SplitAssignment(assignment);
  OverrideApplier applier(key, value);
  cfg.Visit(applier);
  if (!applier.matched()) config_internal::ThrowUnknownOverride(assignment, applier.known_keys());
}

template <class C>
void LoadConfigFromNode(C& cfg, const YAML::Node& root, const std::vector<std::string>& overrides) {
  YamlLoader loader(root, "");
  try {
    cfg.Visit(loader);
    loader.Finish();
  } catch (const YAML::Exception& e) {  // a document yaml-cpp parsed but cannot walk as keys
    throw ConfigError(std::string("config is not a mapping of keys to values: ") + e.what());
  }
  for (const auto& o : overrides) ApplyOverride(cfg, o);
  Validator validator;
  cfg.Visit(validator);
}

template <class C>
void LoadConfig(C& cfg, const std::string& yaml_path, const std::vector<std::string>& overrides) {
  YAML::Node root = yaml_path.empty() ? YAML::Node() : config_internal::LoadYamlFile(yaml_path);
  LoadConfigFromNode(cfg, root, overrides);
}

template <class C>
void LoadConfigFromString(C& cfg, const std::string& yaml_text,
                          const std::vector<std::string>& overrides) {
  LoadConfigFromNode(cfg, config_internal::LoadYamlString(yaml_text), overrides);
}

}  // namespace flam::common
