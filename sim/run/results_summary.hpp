#pragma once

// results.json, written in the run directory when a run ends (beside results.h5 unless --out
// puts that elsewhere): the part of results.h5 a browser
// shows (docs/output.md), as JSON. It holds the root attributes, the attribute groups (the steady
// state of each series, the residence times, the time-mean window, the profiles' wall layers) and
// every one-dimensional dataset that is not a list per particle (the profiles, the residence time
// distribution); the per-cell time-mean fields and the per-particle lists stay in results.h5.

#include <string>

#include "sim/output/results.hpp"

namespace riser {

std::string results_summary_json(const output::Results& results);

}  // namespace riser
