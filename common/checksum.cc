#include "common/checksum.h"

#include <fstream>
#include <stdexcept>
#include <vector>

namespace flam::common {

uint64_t Fnv1a64OfFile(const std::filesystem::path& path, uint64_t* size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  Fnv1a64 h;
  std::vector<char> buf(1 << 16);
  uint64_t total = 0;
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = static_cast<size_t>(in.gcount());
    h.Add(buf.data(), n);
    total += n;
  }
  if (in.bad()) throw std::runtime_error("error reading '" + path.string() + "'");
  if (size) *size = total;
  return h.Value();
}

}  // namespace flam::common
