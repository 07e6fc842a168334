#include "sim/run/snapshot_of.hpp"

namespace riser {
namespace {

output::CellFieldData scalar_field(std::string name, std::string unit, const CellField& field) {
  return {std::move(name), std::move(unit), 1, field.values()};
}

// Gas velocity at cell centres: the mean of the two faces on each axis.
output::CellFieldData velocity_field(const GasSolver& gas) {
  const StaggeredGrid& grid = gas.grid();
  output::CellFieldData field{"gas_velocity", "m/s", 2, {}};
  field.values.reserve(2 * static_cast<std::size_t>(grid.cell_count()));
  for (std::int32_t j = 0; j < grid.ny(); ++j) {
    for (std::int32_t i = 0; i < grid.nx(); ++i) {
      const Vec2 velocity = cell_centre_velocity(grid, gas.state(), i, j);
      field.values.push_back(velocity.x);
      field.values.push_back(velocity.y);
    }
  }
  return field;
}

output::CellFieldData source_field(const Simulation& sim) {
  output::CellFieldData field{"momentum_source", "N/m^3", 2, {}};
  for (const Vec2 f : sim.momentum_source_at_cells()) {
    field.values.push_back(f.x);
    field.values.push_back(f.y);
  }
  return field;
}

output::ParticleData particle_data(const ParticleStore& p) {
  output::ParticleData data;
  const std::size_t n = p.size();
  data.id = p.id;
  for (std::vector<double>* column : {&data.x, &data.y, &data.vx, &data.vy, &data.diameter})
    column->reserve(n);
  data.origin.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    data.x.push_back(p.position[i].x);
    data.y.push_back(p.position[i].y);
    data.vx.push_back(p.velocity[i].x);
    data.vy.push_back(p.velocity[i].y);
    data.diameter.push_back(2.0 * p.radius[i]);
    data.origin.push_back(static_cast<std::uint8_t>(p.origin[i]));
  }
  data.spin = p.spin;
  data.species = p.species;
  return data;
}

}  // namespace

output::Snapshot snapshot_of(const Simulation& sim) {
  const Case& c = sim.spec();
  output::Snapshot snapshot;
  snapshot.step = sim.steps();
  snapshot.time_s = sim.time();
  snapshot.domain_width_m = c.domain.width_m;
  snapshot.domain_height_m = c.domain.height_m;
  for (const Species& s : c.species)
    snapshot.species_names.push_back(s.name);
  if (c.output.particles) snapshot.particles = particle_data(sim.particles());
  if (!sim.has_gas()) return snapshot;
  const GasSolver& gas = sim.gas();
  snapshot.grid =
      output::GridInfo{gas.grid().nx(), gas.grid().ny(), c.domain.width_m, c.domain.height_m};
  for (const GasField field : c.output.gas_fields) {
    switch (field) {
      case GasField::porosity:
        snapshot.fields.push_back(scalar_field("porosity", "1", sim.porosity()));
        break;
      case GasField::gas_velocity:
        snapshot.fields.push_back(velocity_field(gas));
        break;
      case GasField::pressure:
        snapshot.fields.push_back(scalar_field("pressure", "Pa", gas.state().p));
        break;
      case GasField::momentum_source:
        snapshot.fields.push_back(source_field(sim));
        break;
    }
  }
  return snapshot;
}

}  // namespace riser
