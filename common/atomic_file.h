// Whole-file writes that either replace the file completely or leave it as it was: the bytes go
// to a temporary file in the same folder, are flushed and fsync'ed, and only then renamed over the
// target. A full disk or any other write error throws std::runtime_error naming the file and the
// cause, and removes the temporary file.
#pragma once

#include <filesystem>
#include <string_view>

namespace flam::common {

void WriteFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace flam::common
