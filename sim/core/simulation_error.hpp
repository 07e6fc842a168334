#pragma once

// A run cannot go on (runaway collisions, a bed that cannot be placed, a solver that diverges).
// The message says what happened, where and when, and what to change; the run ends as failed.

#include <stdexcept>
#include <string>

namespace riser {

class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace riser
