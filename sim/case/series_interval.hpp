#pragma once

// How often the diagnostic series records: the diagnostics recorder records at this interval,
// and validation checks that it is no shorter than a step and records a bounded number of times;
// and how long a block of the time-mean fields is.

#include <cstddef>

#include "sim/case/case.hpp"

namespace riser {

// Simulated time between records of the diagnostic series: diagnostics.interval_s, or by
// default 1 ms, at least one step, and coarse enough for at most 1e5 records.
double series_interval_s(const Case& c);

// Blocks times cells of the time-mean sums (8 doubles each) a run may keep: 512 MiB at most.
inline constexpr double kMaxTimeMeanBlockCells = 8e6;

// The time-mean sums keep at most this many blocks, merging neighbours in pairs (and doubling
// the block length) past it: 8 MB on the 968 cells of the paper's riser, however long the run.
inline constexpr std::size_t kMaxTimeMeanBlocks = 128;

// Simulated time of a block of the time-mean sums: diagnostics.time_mean_block_s, or by default
// 0.1 s, at least one series interval, and long enough for at most kMaxTimeMeanBlockCells.
double time_mean_block_s(const Case& c);

}  // namespace riser
