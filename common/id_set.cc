#include "common/id_set.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace flam::common {
namespace {

uint32_t ParseId(std::string_view part, std::string_view text) {
  uint64_t value = 0;
  const auto* end = part.data() + part.size();
  const auto [ptr, ec] = std::from_chars(part.data(), end, value);
  if (part.empty() || ec != std::errc() || ptr != end || value > UINT32_MAX) {
    throw std::invalid_argument("'" + std::string(part) + "' in '" + std::string(text) +
                                "' is not an id (an integer in [0, 4294967295])");
  }
  return static_cast<uint32_t>(value);
}

}  // namespace

IdSet IdSet::Parse(std::string_view text) {
  IdSet set;
  std::string_view rest = text;
  while (true) {
    const size_t comma = rest.find(',');
    std::string_view part = rest.substr(0, comma);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    if (part.empty()) {
      throw std::invalid_argument("'" + std::string(text) +
                                  "' has an empty range (expected e.g. '0-255,100000-100255')");
    }
    const size_t dash = part.find('-');
    const uint32_t lo = ParseId(part.substr(0, dash), text);
    const uint32_t hi = dash == std::string_view::npos ? lo : ParseId(part.substr(dash + 1), text);
    if (lo > hi) {
      throw std::invalid_argument("range '" + std::string(part) + "' in '" + std::string(text) +
                                  "' ends before it starts");
    }
    set.ranges_.emplace_back(lo, hi);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  std::sort(set.ranges_.begin(), set.ranges_.end());
  std::vector<std::pair<uint32_t, uint32_t>> merged;
  for (const auto& r : set.ranges_) {
    if (!merged.empty() && uint64_t{r.first} <= uint64_t{merged.back().second} + 1) {
      merged.back().second = std::max(merged.back().second, r.second);
    } else {
      merged.push_back(r);
    }
  }
  set.ranges_ = std::move(merged);
  return set;
}

bool IdSet::Contains(uint32_t id) const {
  auto it = std::upper_bound(ranges_.begin(), ranges_.end(), std::make_pair(id, UINT32_MAX));
  return it != ranges_.begin() && std::prev(it)->second >= id;
}

std::string IdSet::ToString() const {
  std::string out;
  for (const auto& [lo, hi] : ranges_) {
    if (!out.empty()) out += ',';
    out += std::to_string(lo);
    if (hi != lo) out += '-' + std::to_string(hi);
  }
  return out;
}

uint64_t IdSet::size() const {
  uint64_t n = 0;
  for (const auto& [lo, hi] : ranges_) n += uint64_t{hi} - lo + 1;
  return n;
}

}  // namespace flam::common
