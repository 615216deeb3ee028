// The error of everything under render/: rendering or video writing is unavailable or failed. The
// message names the Debian package or the setting to fix.
#pragma once

#include <stdexcept>

namespace flam::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace flam::render
