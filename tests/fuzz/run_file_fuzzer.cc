// Hostile run files (common/config.h): the actor's and the learner's view of a run file (YAML)
// either load or throw ConfigError naming the problem; no other exception, no crash. The input is
// the YAML text, then optionally "\n#SET#\n" and one --set override per line.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "actors/actor/actor_config.h"
#include "common/config.h"
#include "learner/service/learner_config.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

std::vector<std::string> Lines(std::string_view text) {
  std::vector<std::string> out;
  while (!text.empty()) {
    const size_t nl = text.find('\n');
    out.emplace_back(text.substr(0, nl));
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return out;
}

template <class C>
void Load(const std::string& yaml, const std::vector<std::string>& sets) {
  C config;
  try {
    flam::common::LoadConfigFromString(config, yaml, sets);
    (void)flam::common::DumpConfig(config, true);
  } catch (const flam::common::ConfigError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto [yaml, sets] = flam::fuzz::Split(data, size, "\n#SET#\n");
  const std::string text(yaml);
  const std::vector<std::string> overrides = Lines(sets);
  Load<flam::actor::ActorProcessConfig>(text, overrides);
  Load<flam::learner::LearnerProcessConfig>(text, overrides);
  return 0;
}
