#pragma once

// Seconds since the Unix epoch, as the registry stores the time of a submission.

#include <chrono>

namespace riser::server {

inline double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace riser::server
