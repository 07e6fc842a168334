// Writes a small run directory as a run would: four snapshots of a riser being fed from the
// bottom (the first one empty of particles), the XDMF indexes rewritten after each, and
// results.h5. tests/output/check_output.py (h5py) and check_paraview.py (ParaView) read it.
//   riser_output_sample RUN_DIR

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "sim/output/results.hpp"
#include "sim/output/snapshot.hpp"
#include "sim/output/xdmf_index.hpp"

namespace {

using namespace riser::output;

constexpr double kWidth = 0.07;
constexpr double kHeight = 0.378;
constexpr GridInfo kGrid{.nx = 11, .ny = 22, .width_m = kWidth, .height_m = kHeight};
constexpr double kSnapshotInterval = 0.05;
constexpr std::size_t kParticlesFedPerSnapshot = 400;

double cell_x(std::int32_t i) {
  return (i + 0.5) * kWidth / kGrid.nx;
}
double cell_y(std::int32_t j) {
  return (j + 0.5) * kHeight / kGrid.ny;
}

// Dense at the bottom, thinning upwards, with a slow wave across: something to see in a picture.
double porosity(double x, double y, double t) {
  const double wave = 0.2 * std::sin(2 * std::numbers::pi * (x / kWidth + 4 * t));
  return 1.0 - 0.45 * std::exp(-y / 0.08) * (1.0 + wave);
}

std::vector<CellFieldData> gas_fields(double t) {
  CellFieldData eps{.name = "porosity", .unit = "1", .components = 1, .values = {}};
  CellFieldData velocity{.name = "gas_velocity", .unit = "m/s", .components = 2, .values = {}};
  CellFieldData pressure{.name = "pressure", .unit = "Pa", .components = 1, .values = {}};
  CellFieldData source{.name = "momentum_source", .unit = "N/m^3", .components = 2, .values = {}};
  for (std::int32_t j = 0; j < kGrid.ny; ++j) {
    for (std::int32_t i = 0; i < kGrid.nx; ++i) {
      const double e = porosity(cell_x(i), cell_y(j), t);
      eps.values.push_back(e);
      velocity.values.insert(velocity.values.end(), {0.1 * (cell_x(i) / kWidth - 0.5), 3.0 / e});
      pressure.values.push_back(1.2 * 9.81 * (kHeight - cell_y(j)) + 500 * (1 - e));
      source.values.insert(source.values.end(), {0.0, 2000 * (1 - e)});
    }
  }
  return {eps, velocity, pressure, source};
}

// `count` particles, the same ones from snapshot to snapshot (seeded by id), more near the
// bottom; even ids are sand, odd ids alumina.
ParticleData particles(std::size_t count, double t) {
  ParticleData data;
  for (std::size_t p = 0; p < count; ++p) {
    std::mt19937_64 random(p);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const bool sand = p % 2 == 0;
    const double diameter = sand ? 0.4e-3 : 0.8e-3;
    const double u = unit(random);
    data.id.push_back(p);
    data.x.push_back(diameter + (kWidth - 2 * diameter) * unit(random));
    data.y.push_back(std::fmod(diameter + kHeight * u * u + 0.2 * t, kHeight - diameter));
    data.vx.push_back(0.2 * (unit(random) - 0.5));
    data.vy.push_back(1.5 * unit(random));
    data.spin.push_back(100 * (unit(random) - 0.5));
    data.diameter.push_back(diameter);
    data.species.push_back(sand ? 0 : 1);
    data.origin.push_back(1);
  }
  return data;
}

Snapshot snapshot_at(int index) {
  const double t = index * kSnapshotInterval;
  return Snapshot{
      .step = 500 * index,
      .time_s = t,
      .domain_width_m = kWidth,
      .domain_height_m = kHeight,
      .grid = kGrid,
      .fields = gas_fields(t),
      .particles = particles(static_cast<std::size_t>(index) * kParticlesFedPerSnapshot, t),
      .species_names = {"sand", "alumina"}};
}

// Per record: the mean porosity, and the solids fraction of each row of cells.
Results results_of(const std::vector<SnapshotEntry>& entries) {
  Results results;
  results.resolved_case_json = R"({"domain": {"width_m": 0.07, "height_m": 0.378}})";
  results.text_attributes = {{"status", "finished"}, {"riser_version", "sample"}};
  results.number_attributes = {{"wall_time_s", 1.5}, {"steps", 1500}};
  SeriesColumn mean_porosity{"mean_porosity", "1", "porosity averaged over the cells", {}};
  SeriesMatrix profile{.name = "solids_fraction_profile",
                       .unit = "1",
                       .description = "1 - porosity, averaged over each row of cells",
                       .axis_name = "height of the row centres",
                       .axis_unit = "m"};
  for (std::int32_t j = 0; j < kGrid.ny; ++j)
    profile.axis.push_back(cell_y(j));
  for (int record = 0; record <= 15; ++record) {
    const double t = 0.01 * record;
    double sum = 0;
    for (std::int32_t j = 0; j < kGrid.ny; ++j) {
      double row = 0;
      for (std::int32_t i = 0; i < kGrid.nx; ++i)
        row += porosity(cell_x(i), cell_y(j), t);
      profile.values.push_back(1 - row / kGrid.nx);
      sum += row;
    }
    results.series_time_s.push_back(t);
    mean_porosity.values.push_back(sum / (kGrid.nx * kGrid.ny));
  }
  results.series = {mean_porosity};
  results.matrices = {profile};
  results.snapshots = entries;
  return results;
}

void write_sample_run(const std::filesystem::path& run_dir) {
  std::filesystem::create_directories(run_dir / "snapshots");
  std::vector<SnapshotEntry> entries;
  for (int index = 0; index < 4; ++index) {
    const Snapshot snapshot = snapshot_at(index);
    char name[32];
    std::snprintf(name, sizeof name, "snap_%06d.h5", index);
    const std::filesystem::path file = std::filesystem::path("snapshots") / name;
    write_snapshot(run_dir / file, snapshot);
    entries.push_back({file, snapshot.time_s, snapshot.step, snapshot.particles.id.size()});
    write_xdmf_indexes(run_dir, entries, snapshot);
  }
  write_results(run_dir / "results.h5", results_of(entries));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s RUN_DIR\n", argv[0]);
    return 2;
  }
  try {
    write_sample_run(argv[1]);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
