// A set of ids written as a list of inclusive ranges, "0-255,100000-100255" (a single id is a range
// of one: "7"). The run's admitted actor ids (run.actor_ids, common/run_config.h) use it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flam::common {

class IdSet {
 public:
  // Throws std::invalid_argument naming the part that is not "A" or "A-B" with A <= B < 2^32.
  // Overlapping or unsorted ranges are allowed (they are merged); an empty text is an error.
  static IdSet Parse(std::string_view text);

  bool Contains(uint32_t id) const;
  // The canonical text: sorted, merged ranges ("0-3,7").
  std::string ToString() const;
  uint64_t size() const;

 private:
  std::vector<std::pair<uint32_t, uint32_t>> ranges_;  // sorted, disjoint, not adjacent
};

}  // namespace flam::common
