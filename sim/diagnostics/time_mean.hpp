#pragma once

// Time-mean fields per gas cell (docs/operation.md): the gas porosity, velocity and pressure, and
// the solids' area fraction, density, velocity and net mass flux, sampled at every record of the
// diagnostic series. The samples are summed in blocks of simulated time, so that the mean can
// start where the start-up transient is found to end once the run is over, and so that the
// spread of the block means gives each cell's error bar (block averaging over blocks, as
// stationarity.hpp). The memory is bounded however long the run: when a sample would open block
// max_blocks, neighbouring blocks are merged in pairs and the block length doubles (the blocking
// step of Flyvbjerg and Petersen 1989, done as the run goes), so a mean can start on a multiple
// of the current block length. Solids density and flux are per slab cell volume dx dy d, d each
// particle's diameter (the slab convention of the feed, docs/case-file.md).

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "sim/case/series_interval.hpp"
#include "sim/core/binary_archive.hpp"
#include "sim/diagnostics/stationarity.hpp"
#include "sim/simulation.hpp"

namespace riser {

// The quantities summed per cell and block.
enum class MeanQuantity : std::uint8_t {
  porosity,
  gas_u,
  gas_v,
  pressure,
  solids_area_fraction,
  solids_density,
  solids_flux_x,
  solids_flux_y
};
inline constexpr std::size_t kMeanQuantities = 8;

// A field of the time means: `components` values per cell, cells in row-major order (j, i).
struct MeanField {
  std::string_view name;
  std::string_view unit;
  int components = 1;
  std::vector<double> mean;
  std::vector<double> standard_error;  // from the spread of the block means
};

struct TimeMeans {
  double from_s = 0.0;  // the start of the first block kept
  double to_s = 0.0;    // the last sample kept
  std::size_t blocks = 0;
  std::size_t samples = 0;
  std::vector<MeanField> fields;  // porosity, gas_velocity, pressure, solids_area_fraction,
                                  // solids_density, solids_velocity, solids_mass_flux
};

class TimeMeanFields {
 public:
  // No fields: the case has no gas, so no grid.
  TimeMeanFields() = default;
  TimeMeanFields(const Simulation& sim, double block_s,
                 std::size_t max_blocks = kMaxTimeMeanBlocks);

  bool active() const { return cells_ > 0; }
  void sample(const Simulation& sim);

  // The means over the blocks that start at or after from_s (every sample of them).
  TimeMeans means_from(double from_s) const;

  // The mean of quantity q in cell c over block b, for the profiles of riser_profiles.hpp.
  std::size_t block_count() const { return block_samples_.size(); }
  double block_start_s(std::size_t b) const;   // blocks hold (start, start + block]
  double block_s() const { return block_s_; }  // the current block length
  std::int64_t block_samples(std::size_t b) const { return block_samples_[b]; }
  double block_mean(std::size_t b, MeanQuantity q, std::size_t cell) const;
  std::size_t cells() const { return cells_; }

  // What changes as the run goes, for checkpoints: one list for writing and reading alike.
  template <typename Archive, typename Fields>
  static void transfer(Archive& archive, Fields& fields) {
    archive.values(fields.sums_);
    archive.values(fields.block_samples_);
    archive.value(fields.last_sample_s_);
    archive.value(fields.block_s_);
  }

 private:
  std::size_t index(std::size_t b, MeanQuantity q, std::size_t cell) const {
    return (b * kMeanQuantities + static_cast<std::size_t>(q)) * cells_ + cell;
  }

  // Merges blocks 2k and 2k + 1 into block k and doubles the block length.
  void merge_block_pairs();

  std::size_t cells_ = 0;
  std::size_t max_blocks_ = kMaxTimeMeanBlocks;
  double block_s_ = 0.0;
  std::vector<double> sums_;  // block, quantity, cell
  std::vector<std::int64_t> block_samples_;
  double last_sample_s_ = 0.0;
};

}  // namespace riser
