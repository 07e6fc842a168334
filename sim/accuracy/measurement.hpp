#pragma once

// What one run of the accuracy-cost matrix measures: its error in the reference's own terms and
// its cost in wall seconds, in steps and per stage.

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sim/simulation.hpp"

namespace riser {

// One cost knob of a setting: a dotted case member ("time.dt_s") and its value.
struct Knob {
  std::string member;
  double value = 0.0;
};

struct Measurement {
  double error = 0.0;
  // Standard error of `error` over the seeds of a statistical scene (0 for a single run).
  double error_scatter = 0.0;
  std::int64_t seeds = 1;
  std::int64_t steps = 0;
  double wall_s = 0.0;  // the time stepping, without building the case's initial state
  StageTimes stages;    // zero for particle-only scenes, which have one stage
  double outer_iterations_per_step = 0.0;
};

// The JSON merge patch that sets every knob, e.g. {"time": {"dt_s": 0.0001}}.
std::string knob_patch(const std::vector<Knob>& knobs);

// Wall seconds since construction.
class WallClock {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Steps `sim` to its end, calling observe(sim, report) after every step; fills steps, wall_s,
// stages and SIMPLE iterations of `m`.
template <typename Observe>
void run_to_end(Simulation& sim, Measurement& m, Observe observe) {
  const WallClock clock;
  double iterations = 0.0;
  while (!sim.finished()) {
    const StepReport report = sim.step();
    m.stages += report.times;
    if (report.gas) iterations += report.gas->outer_iterations;
    ++m.steps;
    observe(sim, report);
  }
  m.wall_s = clock.seconds();
  m.outer_iterations_per_step = m.steps > 0 ? iterations / static_cast<double>(m.steps) : 0.0;
}

}  // namespace riser
