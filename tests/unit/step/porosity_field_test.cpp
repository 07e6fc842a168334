// The porosity stage (sim/step/porosity_field.cpp, paper eqs 22-23): the area of every disk is
// counted once over the cells, through periodic sides too; eq 23 maps a hexagonal monolayer to
// a simple cubic packing; the floor is applied and counted.

#include "sim/step/porosity_field.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "sim/core/rng.hpp"
#include "sim/models/coupling/porosity_model.hpp"

namespace riser {
namespace {

constexpr double kPi = std::numbers::pi;

ParticleStore random_particles(int count, double width, double height, double r,
                               std::uint64_t seed) {
  ParticleStore store;
  Rng rng(seed, 0);
  for (int k = 0; k < count; ++k) {
    NewParticle p;
    p.position = {rng.uniform(0.0, width), rng.uniform(r, height - r)};
    p.radius = r;
    p.density = 2650.0;
    store.add(p);
  }
  return store;
}

TEST(PorosityField, SolidsAreaIsConservedThroughPeriodicSides) {
  const StaggeredGrid grid(22, 44, 0.07, 0.378, true, false);
  const double r = 0.35e-3;
  const ParticleStore store = random_particles(3000, 0.07, 0.378, r, 1);
  PorositySettings settings{PorosityConversion::area_2d, 0.0};
  CellField fraction;
  CellField eps;
  compute_porosity(store, grid, settings, fraction, eps);
  double area = 0.0;
  for (const double f : fraction.values())
    area += f * grid.dx() * grid.dy();
  const double expected = 3000 * kPi * r * r;
  EXPECT_NEAR(area, expected, 1e-12 * expected);
  for (std::size_t c = 0; c < eps.size(); ++c)
    EXPECT_DOUBLE_EQ(eps.values()[c], 1.0 - fraction.values()[c]);
}

// Eq 23 sends the densest 2D packing, the hexagonal monolayer, to a 3D packing: the paper's
// coefficient to simple cubic (pi / 6), Hoomans et al.'s (1996) to face-centred cubic
// (pi / (3 sqrt 2)); both leave empty gas empty.
TEST(PorosityField, HexagonalMonolayerMapsToSimpleCubicOrFaceCentredCubicPacking) {
  const double solids_2d = kPi / (2.0 * std::sqrt(3.0));
  EXPECT_NEAR(porosity_3d_from_2d(1.0 - solids_2d, eq23_paper_coefficient()), 1.0 - kPi / 6.0,
              1e-14);
  EXPECT_NEAR(porosity_3d_from_2d(1.0 - solids_2d, eq23_hoomans_coefficient()),
              1.0 - kPi / (3.0 * std::sqrt(2.0)), 1e-14);
  EXPECT_DOUBLE_EQ(porosity_3d_from_2d(1.0, eq23_paper_coefficient()), 1.0);
  EXPECT_DOUBLE_EQ(porosity_3d_from_2d(1.0, eq23_hoomans_coefficient()), 1.0);
}

TEST(PorosityField, TheConversionIsTheCasesChoice) {
  const StaggeredGrid grid(1, 1, 2e-3, 2e-3);
  ParticleStore store;
  NewParticle p;
  p.position = {1e-3, 1e-3};
  p.radius = 0.5e-3;
  p.density = 2650.0;
  store.add(p);
  CellField fraction, eps;
  compute_porosity(store, grid, {PorosityConversion::hoomans_fcc, 0.05}, fraction, eps);
  const double eps_2d = 1.0 - fraction.values()[0];
  EXPECT_DOUBLE_EQ(eps.values()[0], porosity_3d_from_2d(eps_2d, eq23_hoomans_coefficient()));
  compute_porosity(store, grid, {PorosityConversion::ouyang_li_3d, 0.05}, fraction, eps);
  EXPECT_DOUBLE_EQ(eps.values()[0], porosity_3d_from_2d(eps_2d, eq23_paper_coefficient()));
  compute_porosity(store, grid, {PorosityConversion::area_2d, 0.05}, fraction, eps);
  EXPECT_DOUBLE_EQ(eps.values()[0], eps_2d);
}

TEST(PorosityField, FloorIsAppliedAndCounted) {
  const StaggeredGrid grid(1, 1, 2e-3, 2e-3);
  ParticleStore store;
  NewParticle p;
  p.position = {1e-3, 1e-3};
  p.radius = 0.99e-3;  // covers pi/4 of the cell: eps_2d = 0.23, eps_3d = 0.59
  p.density = 2650.0;
  store.add(p);
  CellField fraction;
  CellField eps;
  const PorosityReport report =
      compute_porosity(store, grid, {PorosityConversion::ouyang_li_3d, 0.7}, fraction, eps);
  EXPECT_EQ(report.floored_cells, 1);
  EXPECT_DOUBLE_EQ(eps.values()[0], 0.7);
  EXPECT_NEAR(report.lowest_before_floor,
              porosity_3d_from_2d(1.0 - fraction.values()[0], eq23_paper_coefficient()), 1e-15);
  EXPECT_LT(report.lowest_before_floor, 0.7);
}

}  // namespace
}  // namespace riser
