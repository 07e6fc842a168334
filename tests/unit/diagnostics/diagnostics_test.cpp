// The diagnostic series (sim/diagnostics/diagnostics.cpp) against the invariants they report on:
// particles are counted once (per species, per origin, in the histograms and the height bins),
// the particle number balances (initial + fed - left), the solids mass falls by exactly what the
// outflow rate says left, an elastic smooth gas keeps its kinetic energy, records come at
// t = 0, every interval and at the end, and the self-disturbance columns come with
// coupling.undisturbed_gas_velocity only.

#include "sim/diagnostics/diagnostics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "sim/models/feed/feed_rate.hpp"
#include "tests/support/scene.hpp"

namespace riser {
namespace {

const std::vector<double>& column(const SeriesTable& t, const std::string& name) {
  for (const SeriesColumn& c : t.columns())
    if (c.name == name) return c.values;
  ADD_FAILURE() << "no column " << name;
  static const std::vector<double> none;
  return none;
}

// The sum of each record's row of a matrix.
std::vector<double> row_sums(const SeriesTable& t, const std::string& name) {
  for (const SeriesMatrix& m : t.matrices()) {
    if (m.name != name) continue;
    std::vector<double> sums;
    for (std::size_t r = 0; r < t.records(); ++r)
      sums.push_back(std::accumulate(
          m.values.begin() + static_cast<std::ptrdiff_t>(r * m.axis.size()),
          m.values.begin() + static_cast<std::ptrdiff_t>((r + 1) * m.axis.size()), 0.0));
    return sums;
  }
  ADD_FAILURE() << "no matrix " << name;
  return {};
}

// 300 sand particles falling out of a box whose floor is an outlet, no gas: all of them leave
// within 0.2 s, so that the outflow is the whole bed.
Case draining_box() {
  return test::preset_case("resting_bed", R"({
      "boundaries": {"bottom": {"kind": "outlet"}},
      "initial_particles": {"random_beds": [{"count": 300,
          "region": {"x_min_m": 0, "x_max_m": 0.07, "y_min_m": 0.02, "y_max_m": 0.07}}]},
      "time": {"end_s": 0.2}, "diagnostics": {"interval_s": 0.01}})");
}

TEST(Diagnostics, ADrainingBedBalancesItsNumberAndMassAndCountsEachParticleOnce) {
  Simulation sim(draining_box());
  DiagnosticsRecorder recorder(sim);
  while (!sim.finished())
    recorder.observe(sim, sim.step());
  const SeriesTable& t = recorder.series();
  const Species& sand = sim.spec().species.front();
  const double particle_mass = sphere_mass(sand.diameter_m, sand.density_kg_m3);
  const std::vector<double>& in_riser = column(t, "particles_in_riser");
  const std::vector<double>& left = column(t, "left_sand");
  const std::vector<double>& mass = column(t, "solids_mass");
  const std::vector<double>& outflow = column(t, "solids_outflow_rate");
  const std::vector<double> heights = row_sums(t, "height_distribution_sand");
  const std::vector<double> velocities = row_sums(t, "vertical_velocity_histogram");
  const std::vector<double>& velocity_outside = column(t, "vertical_velocity_out_of_range");
  ASSERT_EQ(in_riser.front(), 300.0);
  EXPECT_EQ(in_riser.back(), 0.0) << "the bed drained";
  double left_mass = 0.0;
  for (std::size_t r = 0; r < t.records(); ++r) {
    EXPECT_EQ(column(t, "particle_count_error")[r], 0.0) << r;
    EXPECT_EQ(in_riser[r], column(t, "particles_sand")[r]);
    EXPECT_EQ(in_riser[r], 300.0 - left[r]);
    EXPECT_EQ(in_riser[r], column(t, "initial_particles_in_riser")[r]);
    EXPECT_EQ(left[r], column(t, "left_initial_sand")[r]);
    EXPECT_EQ(heights[r], in_riser[r]) << "every particle in one height bin";
    EXPECT_EQ(velocities[r] + velocity_outside[r], in_riser[r]);
    EXPECT_NEAR(mass[r], in_riser[r] * particle_mass, 1e-12 * 300 * particle_mass);
    if (r > 0) left_mass += outflow[r] * (t.time()[r] - t.time()[r - 1]);
    EXPECT_NEAR(left_mass, left[r] * particle_mass, 1e-12 * 300 * particle_mass)
        << "the outflow rate integrates to the mass that left, record " << r;
  }
}

TEST(Diagnostics, RecordsComeAtTheStartEveryIntervalAndAtTheEnd) {
  Case c = draining_box();
  c.time.end_s = 0.0255;  // not a whole number of intervals: 25 steps of 1 ms (halves round down)
  Simulation sim(c);
  DiagnosticsRecorder recorder(sim);
  while (!sim.finished())
    recorder.observe(sim, sim.step());
  const std::vector<double>& times = recorder.series().time();
  ASSERT_EQ(times.size(), 4u);
  EXPECT_EQ(times[0], 0.0);
  EXPECT_NEAR(times[1], 0.01, 1e-12);
  EXPECT_NEAR(times[2], 0.02, 1e-12);
  EXPECT_NEAR(times[3], 0.025, 1e-12) << "the last step is recorded";
  EXPECT_EQ(recorder.totals().steps, 25);
}

bool has_column(const SeriesTable& t, const std::string& name) {
  for (const SeriesColumn& c : t.columns())
    if (c.name == name) return true;
  return false;
}

// The reference riser's first 20 ms, its initial bed in the rising gas.
TEST(Diagnostics, TheSelfDisturbanceIsRecordedOnlyWithTheUndisturbedVelocity) {
  for (const bool undisturbed : {false, true}) {
    Simulation sim(test::preset_case(
        "inelastic", std::string(R"({"time": {"end_s": 0.02}, "diagnostics": {"interval_s": 0.01},
            "coupling": {"undisturbed_gas_velocity": )") +
                         (undisturbed ? "true" : "false") + "}}"));
    DiagnosticsRecorder recorder(sim);
    while (!sim.finished())
      recorder.observe(sim, sim.step());
    const SeriesTable& t = recorder.series();
    ASSERT_EQ(has_column(t, "mean_self_disturbance"), undisturbed);
    ASSERT_EQ(has_column(t, "self_disturbance_limited"), undisturbed);
    if (!undisturbed) continue;
    // The bed's particles slow the gas they see by a part of their slip of about 5 m/s
    // (measured 0.19 m/s), and none has drag enough to need the estimate's limit.
    EXPECT_GT(column(t, "mean_self_disturbance").back(), 0.1);
    EXPECT_LT(column(t, "mean_self_disturbance").back(), 0.3);
    EXPECT_EQ(column(t, "self_disturbance_limited").back(), 0.0);
    EXPECT_GT(column(t, "particles_in_riser").back(), 700.0);
  }
}

// The reference riser's first 20 ms: its TC model's elastic collisions and PISO's correctors,
// as the series and the totals record them and as the steps reported them.
TEST(Diagnostics, TheRemedysCollisionsAndThePressureCorrectionsAreWhatTheStepsReported) {
  Simulation sim(test::preset_case(
      "inelastic", R"({"time": {"end_s": 0.02}, "diagnostics": {"interval_s": 0.005}})"));
  DiagnosticsRecorder recorder(sim);
  std::int64_t remedied = 0;
  int most_corrections = 0;
  while (!sim.finished()) {
    const StepReport report = sim.step();
    remedied += report.sequence.remedy_collisions;
    most_corrections = std::max(most_corrections, report.gas->pressure_corrections);
    recorder.observe(sim, report);
  }
  const SeriesTable& t = recorder.series();
  const std::vector<double>& series = column(t, "remedy_collisions");
  EXPECT_EQ(std::accumulate(series.begin(), series.end(), 0.0), static_cast<double>(remedied));
  EXPECT_EQ(recorder.totals().remedy_collisions, remedied);
  EXPECT_LE(remedied, recorder.totals().pair_collisions + recorder.totals().wall_collisions);
  const std::vector<double>& corrections = column(t, "pressure_corrections");
  EXPECT_EQ(*std::max_element(corrections.begin(), corrections.end()), most_corrections);
  EXPECT_EQ(most_corrections, 2) << "the preset's PISO: two correctors, none added";
  EXPECT_EQ(recorder.totals().most_outer_iterations, 1) << "PISO has no outer iterations";
  // Without a remedy there is nothing to count, and no column.
  Simulation plain(test::preset_case("granular_gas_cooling", R"({"collisions": {
      "collapse_remedy": {"kind": "none"}}, "time": {"end_s": 0.01}})"));
  EXPECT_FALSE(has_column(DiagnosticsRecorder(plain).series(), "remedy_collisions"));
}

TEST(Diagnostics, AnElasticSmoothGasKeepsItsKineticEnergy) {
  Simulation sim(test::preset_case("granular_gas_cooling", R"({"collisions": {
      "particle_particle": {"restitution": 1.0, "friction": 0.0}},
      "time": {"end_s": 0.05}, "diagnostics": {"interval_s": 0.01}})"));
  DiagnosticsRecorder recorder(sim);
  while (!sim.finished())
    recorder.observe(sim, sim.step());
  const std::vector<double>& energy = column(recorder.series(), "particle_kinetic_energy");
  const std::vector<double>& collisions = column(recorder.series(), "pair_collisions");
  ASSERT_GT(energy.front(), 0.0);
  EXPECT_GT(std::accumulate(collisions.begin(), collisions.end(), 0.0), 1000.0);
  for (const double e : energy)
    EXPECT_NEAR(e, energy.front(), 1e-11 * energy.front());
  EXPECT_EQ(recorder.totals().pair_collisions,
            static_cast<std::int64_t>(std::accumulate(collisions.begin(), collisions.end(), 0.0)));
}

}  // namespace
}  // namespace riser
