#include "sim/diagnostics/time_mean.hpp"

#include <algorithm>
#include <cmath>

#include "sim/step/particle_drag.hpp"

namespace riser {
namespace {

// Block b holds the samples of (b B, (b + 1) B], and block 0 the one at t = 0 too, so that a run
// that ends on a block's end ends a full block; 1e-9 of a block absorbs the rounding of
// t = steps x dt at a block's end. A run that ends inside a block (more likely once blocks have
// merged) ends with a partial one, whose mean counts as a full block's in the error bars.
std::size_t block_of(double time_s, double block_s) {
  const double blocks_ended = std::ceil(time_s / block_s - 1e-9);
  return blocks_ended < 1.0 ? 0 : static_cast<std::size_t>(blocks_ended) - 1;
}

}  // namespace

TimeMeanFields::TimeMeanFields(const Simulation& sim, double block_s, std::size_t max_blocks)
    : max_blocks_(std::max<std::size_t>(max_blocks, 2)), block_s_(block_s) {
  if (!sim.has_gas()) return;
  cells_ = static_cast<std::size_t>(sim.gas().grid().cell_count());
}

void TimeMeanFields::sample(const Simulation& sim) {
  if (!active()) return;
  std::size_t b = block_of(sim.time(), block_s_);
  while (b >= max_blocks_) {
    merge_block_pairs();
    b = block_of(sim.time(), block_s_);
  }
  if (b >= block_samples_.size()) {
    block_samples_.resize(b + 1, 0);
    sums_.resize((b + 1) * kMeanQuantities * cells_, 0.0);
  }
  ++block_samples_[b];
  last_sample_s_ = sim.time();
  const StaggeredGrid& grid = sim.gas().grid();
  const GasState& gas = sim.gas().state();
  const auto add = [this, b](MeanQuantity q, std::size_t cell, double value) {
    sums_[index(b, q, cell)] += value;
  };
  for (std::int32_t j = 0; j < grid.ny(); ++j) {
    for (std::int32_t i = 0; i < grid.nx(); ++i) {
      const CellIdx c = grid.cell(i, j);
      const auto cell = static_cast<std::size_t>(c.value);
      add(MeanQuantity::porosity, cell, sim.porosity()[c]);
      // The cell-centre velocity of the snapshots.
      const Vec2 velocity = cell_centre_velocity(grid, gas, i, j);
      add(MeanQuantity::gas_u, cell, velocity.x);
      add(MeanQuantity::gas_v, cell, velocity.y);
      add(MeanQuantity::pressure, cell, gas.p[c]);
      add(MeanQuantity::solids_area_fraction, cell, sim.solids_area_fraction()[c]);
    }
  }
  const ParticleStore& p = sim.particles();
  const double cell_area = grid.dx() * grid.dy();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto cell = static_cast<std::size_t>(cell_of(grid, p.position[k]).value);
    const double density = p.mass_of(k) / (cell_area * 2.0 * p.radius[k]);
    add(MeanQuantity::solids_density, cell, density);
    add(MeanQuantity::solids_flux_x, cell, density * p.velocity[k].x);
    add(MeanQuantity::solids_flux_y, cell, density * p.velocity[k].y);
  }
}

void TimeMeanFields::merge_block_pairs() {
  const std::size_t blocks = block_samples_.size();
  const std::size_t merged = (blocks + 1) / 2;
  const std::size_t block_values = kMeanQuantities * cells_;
  for (std::size_t k = 0; k < merged; ++k) {
    // Block k takes 2k and, unless 2k is the last, 2k + 1; writing k never overwrites a block
    // still to be read.
    const bool pair = 2 * k + 1 < blocks;
    for (std::size_t v = 0; v < block_values; ++v) {
      sums_[k * block_values + v] =
          sums_[2 * k * block_values + v] + (pair ? sums_[(2 * k + 1) * block_values + v] : 0.0);
    }
    block_samples_[k] = block_samples_[2 * k] + (pair ? block_samples_[2 * k + 1] : 0);
  }
  block_samples_.resize(merged);
  sums_.resize(merged * block_values);
  block_s_ *= 2.0;
}

double TimeMeanFields::block_start_s(std::size_t b) const {
  return static_cast<double>(b) * block_s_;
}

double TimeMeanFields::block_mean(std::size_t b, MeanQuantity q, std::size_t cell) const {
  const std::int64_t n = block_samples_[b];
  return n > 0 ? sums_[index(b, q, cell)] / static_cast<double>(n) : 0.0;
}

TimeMeans TimeMeanFields::means_from(double from_s) const {
  TimeMeans means;
  if (!active()) return means;
  std::size_t first = block_of(from_s, block_s_);
  if (block_start_s(first) + 1e-9 * block_s_ < from_s) ++first;
  std::vector<std::size_t> kept;
  for (std::size_t b = first; b < block_samples_.size(); ++b) {
    if (block_samples_[b] > 0) kept.push_back(b);
  }
  means.from_s = block_start_s(first);
  means.to_s = last_sample_s_;
  means.blocks = kept.size();
  for (const std::size_t b : kept)
    means.samples += static_cast<std::size_t>(block_samples_[b]);
  // Every sample weighs the same in the mean; the error bar comes from the block means.
  const auto mean_of = [&](MeanQuantity q, std::size_t cell) {
    double sum = 0.0;
    for (const std::size_t b : kept)
      sum += sums_[index(b, q, cell)];
    return means.samples > 0 ? sum / static_cast<double>(means.samples) : 0.0;
  };
  std::vector<double> per_block(kept.size());
  const auto error_of = [&](const auto& value_in_block) {
    for (std::size_t k = 0; k < kept.size(); ++k)
      per_block[k] = value_in_block(kept[k]);
    return blocked_mean(per_block).standard_error;
  };
  const auto scalar = [&](std::string_view name, std::string_view unit, MeanQuantity q) {
    MeanField field{.name = name, .unit = unit};
    for (std::size_t c = 0; c < cells_; ++c) {
      field.mean.push_back(mean_of(q, c));
      field.standard_error.push_back(error_of([&](std::size_t b) { return block_mean(b, q, c); }));
    }
    means.fields.push_back(std::move(field));
  };
  const auto vector = [&](std::string_view name, std::string_view unit, MeanQuantity qx,
                          MeanQuantity qy) {
    MeanField field{.name = name, .unit = unit, .components = 2};
    for (std::size_t c = 0; c < cells_; ++c) {
      for (const MeanQuantity q : {qx, qy}) {
        field.mean.push_back(mean_of(q, c));
        field.standard_error.push_back(
            error_of([&](std::size_t b) { return block_mean(b, q, c); }));
      }
    }
    means.fields.push_back(std::move(field));
  };
  scalar("porosity", "1", MeanQuantity::porosity);
  vector("gas_velocity", "m/s", MeanQuantity::gas_u, MeanQuantity::gas_v);
  scalar("pressure", "Pa", MeanQuantity::pressure);
  scalar("solids_area_fraction", "1", MeanQuantity::solids_area_fraction);
  scalar("solids_density", "kg/m^3", MeanQuantity::solids_density);
  // The mass-weighted solids velocity R: the mean flux over the mean density, and its error bar
  // by the delta method, from the block means of (flux - R density) / mean density.
  MeanField velocity{.name = "solids_velocity", .unit = "m/s", .components = 2};
  for (std::size_t c = 0; c < cells_; ++c) {
    const double density = mean_of(MeanQuantity::solids_density, c);
    for (const MeanQuantity q : {MeanQuantity::solids_flux_x, MeanQuantity::solids_flux_y}) {
      const double ratio = density > 0.0 ? mean_of(q, c) / density : 0.0;
      velocity.mean.push_back(ratio);
      velocity.standard_error.push_back(density > 0.0 ? error_of([&](std::size_t b) {
        return (block_mean(b, q, c) - ratio * block_mean(b, MeanQuantity::solids_density, c)) /
               density;
      })
                                                      : 0.0);
    }
  }
  means.fields.push_back(std::move(velocity));
  vector("solids_mass_flux", "kg/(m^2 s)", MeanQuantity::solids_flux_x,
         MeanQuantity::solids_flux_y);
  return means;
}

}  // namespace riser
