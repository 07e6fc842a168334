#include "sim/case/case_validation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "sim/case/step_count.hpp"
#include "sim/models/boundary/inflow_profile.hpp"
#include "sim/models/feed/feed_rate.hpp"
#include "sim/particles/overlap_check.hpp"

namespace riser {
namespace {

// Records of the diagnostic series one run may keep in memory and write.
constexpr double kMaxSeriesRecords = 1e6;

using spec::format_number;
using spec::in_quotes;

constexpr std::string_view side_name(Side side) {
  constexpr std::array<std::string_view, 4> names = {"left", "right", "bottom", "top"};
  return names[static_cast<std::size_t>(side)];
}

constexpr Side opposite(Side side) {
  switch (side) {
    case Side::left:
      return Side::right;
    case Side::right:
      return Side::left;
    case Side::bottom:
      return Side::top;
    case Side::top:
      return Side::bottom;
  }
  return side;
}

double disk_area(double diameter) {
  return std::numbers::pi * 0.25 * diameter * diameter;
}

double overlap_area(const Region& a, const Region& b) {
  const double w = std::min(a.x_max_m, b.x_max_m) - std::max(a.x_min_m, b.x_min_m);
  const double h = std::min(a.y_max_m, b.y_max_m) - std::max(a.y_min_m, b.y_min_m);
  return w > 0.0 && h > 0.0 ? w * h : 0.0;
}

double region_area(const Region& r) {
  return (r.x_max_m - r.x_min_m) * (r.y_max_m - r.y_min_m);
}

class Checker {
 public:
  Checker(const Case& c, const CaseLimits& limits) : c_(c), limits_(limits) {}

  std::vector<CaseError> run() {
    check_species();
    check_boundaries();
    check_gas();
    check_collisions();
    check_coupling();
    check_initial_particles();
    check_feed();
    check_time_and_output();
    check_particle_limit();
    return std::move(errors_);
  }

 private:
  void error(std::string pointer, std::string message) {
    errors_.push_back({std::move(pointer), std::move(message)});
  }

  const Species* find_species(std::string_view name) const {
    const auto found = std::find_if(c_.species.begin(), c_.species.end(),
                                    [name](const Species& s) { return s.name == name; });
    return found == c_.species.end() ? nullptr : &*found;
  }

  void check_species_name(std::string_view name, const std::string& pointer) {
    if (find_species(name) != nullptr) return;
    std::vector<std::string_view> names;
    for (const Species& s : c_.species)
      names.push_back(s.name);
    error(pointer, "unknown species " + in_quotes(name) +
                       "; nearest: " + in_quotes(spec::nearest_name(name, names)));
  }

  bool periodic(Side side) const { return c_.boundaries[side].kind == BoundaryKind::periodic; }

  double largest_diameter() const {
    double largest = 0.0;
    for (const Species& s : c_.species)
      largest = std::max(largest, s.diameter_m);
    return largest;
  }

  void check_species() {
    for (std::size_t i = 0; i < c_.species.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (c_.species[i].name == c_.species[j].name) {
          error("/species/" + std::to_string(i) + "/name",
                "duplicate species name " + in_quotes(c_.species[i].name) + " (also /species/" +
                    std::to_string(j) + ")");
        }
      }
    }
  }

  void check_profile(const Boundary& boundary, double length, const std::string& pointer) {
    for (std::size_t i = 0; i < boundary.inflow_profile.size(); ++i) {
      const double position = boundary.inflow_profile[i].position_m;
      const std::string point = pointer + "/inflow_profile/" + std::to_string(i) + "/position_m";
      if (position > length) {
        error(point, format_number(position) + " m is beyond the side's length; allowed: [0, " +
                         format_number(length) + "] m");
      }
      if (i > 0 && position <= boundary.inflow_profile[i - 1].position_m) {
        error(point, "positions must increase strictly; " + format_number(position) +
                         " m follows " + format_number(boundary.inflow_profile[i - 1].position_m) +
                         " m");
      }
    }
  }

  void check_boundaries() {
    double inflow = 0.0;
    bool has_outlet = false;
    std::string inlets;
    for (const Side side : kAllSides) {
      const Boundary& boundary = c_.boundaries[side];
      const std::string pointer = "/boundaries/" + std::string(side_name(side));
      if (boundary.kind == BoundaryKind::periodic && !periodic(opposite(side))) {
        error(pointer + "/kind", "periodic needs the opposite side (" +
                                     std::string(side_name(opposite(side))) +
                                     ") to be periodic too");
      }
      has_outlet = has_outlet || boundary.kind == BoundaryKind::outlet;
      if (boundary.kind != BoundaryKind::velocity_inlet) continue;
      if (!c_.gas) {
        error(pointer + "/kind",
              "velocity_inlet needs a gas; with \"gas\": null use \"wall\" or \"outlet\"");
      }
      const double length = side_length(c_.domain, side);
      check_profile(boundary, length, pointer);
      inflow += inflow_volume_rate(boundary, length);
      inlets += (inlets.empty() ? "" : ", ") + std::string(side_name(side));
    }
    if (!c_.gas) return;
    // The gas is incompressible: what flows in must be able to leave.
    if (inflow > 0.0 && !has_outlet) {
      error("/boundaries", "gas flows in through the " + inlets +
                               " side but no side is an outlet; make one an outlet");
    }
    const bool all_periodic = periodic(Side::left) && periodic(Side::bottom);
    if (all_periodic && c_.gravity_m_s2 != Vec2{}) {
      error("/gravity_m_s2",
            "a gas periodic on all sides has no wall or outlet to hold it against gravity and "
            "accelerates without bound; use walls on one pair of sides or zero gravity");
    }
  }

  void check_gas() {
    if (!c_.gas) return;
    const GasGrid& grid = c_.gas->grid;
    const std::int64_t cells = grid.nx * grid.ny;
    if (cells > limits_.max_cells) {
      error("/gas/grid", std::to_string(cells) +
                             " cells (nx * ny) exceed the limit; allowed: at most " +
                             std::to_string(limits_.max_cells));
    }
    const GasSolver& solver = c_.gas->solver;
    if (solver.max_piso_correctors < solver.piso_correctors) {
      error("/gas/solver/max_piso_correctors",
            std::to_string(solver.max_piso_correctors) + " is fewer than piso_correctors (" +
                std::to_string(solver.piso_correctors) +
                "); allowed: " + std::to_string(solver.piso_correctors) + " to 50");
    }
    const double largest = largest_diameter();
    const double dx = c_.domain.width_m / static_cast<double>(grid.nx);
    const double dy = c_.domain.height_m / static_cast<double>(grid.ny);
    if (largest > 0.0 && std::min(dx, dy) < largest) {
      const auto nx_max = static_cast<std::int64_t>(std::floor(c_.domain.width_m / largest));
      const auto ny_max = static_cast<std::int64_t>(std::floor(c_.domain.height_m / largest));
      error("/gas/grid", "cells of " + format_number(dx) + " m x " + format_number(dy) +
                             " m are smaller than the largest particle (" + format_number(largest) +
                             " m): porosity and drag assume particles smaller than cells (the "
                             "paper's are 4.5 d); allowed: nx <= " +
                             std::to_string(nx_max) + ", ny <= " + std::to_string(ny_max));
    }
  }

  void check_collisions() {
    const auto& pairs = c_.collisions.pair_overrides;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const std::string pointer = "/collisions/pair_overrides/" + std::to_string(i) + "/species";
      for (std::size_t k = 0; k < pairs[i].species.size(); ++k) {
        check_species_name(pairs[i].species[k], pointer + "/" + std::to_string(k));
      }
      for (std::size_t j = 0; j < i; ++j) {
        const auto& a = pairs[i].species;
        const auto& b = pairs[j].species;
        if ((a[0] == b[0] && a[1] == b[1]) || (a[0] == b[1] && a[1] == b[0])) {
          error(pointer, "pair " + in_quotes(a[0]) + ", " + in_quotes(a[1]) +
                             " is overridden twice (also /collisions/pair_overrides/" +
                             std::to_string(j) + ")");
        }
      }
    }
    const auto& walls = c_.collisions.wall_overrides;
    for (std::size_t i = 0; i < walls.size(); ++i) {
      const std::string pointer = "/collisions/wall_overrides/" + std::to_string(i) + "/species";
      check_species_name(walls[i].species, pointer);
      for (std::size_t j = 0; j < i; ++j) {
        if (walls[i].species == walls[j].species) {
          error(pointer, "species " + in_quotes(walls[i].species) +
                             " is overridden twice (also /collisions/wall_overrides/" +
                             std::to_string(j) + ")");
        }
      }
    }
    const CollapseRemedy& remedy = c_.collisions.collapse_remedy;
    if (remedy.kind == CollapseRemedyKind::tc_model && remedy.contact_duration_s >= c_.time.dt_s) {
      error("/collisions/collapse_remedy/contact_duration_s",
            format_number(remedy.contact_duration_s) +
                " s is not shorter than the time step, so nearly every collision would be "
                "elastic; allowed: < time.dt_s (" +
                format_number(c_.time.dt_s) + " s)");
    }
  }

  void check_coupling() {
    if (!c_.gas && c_.coupling.mode != CouplingMode::none) {
      error("/coupling/mode", "a case without gas allows only \"none\"");
    }
  }

  // Checks the names and the sum of a species-fraction map; returns the largest diameter given a
  // non-zero fraction.
  double check_fractions(const SpeciesFractions& fractions, const std::string& pointer) {
    if (c_.species.empty()) {
      error("/species", "particles are placed or fed, so at least one species is needed");
      return 0.0;
    }
    if (fractions.empty()) {
      error(pointer, "required with more than one species: the number fraction of each");
      return 0.0;
    }
    double sum = 0.0;
    double largest = 0.0;
    for (const auto& [name, fraction] : fractions) {
      check_species_name(name, pointer + "/" + spec::pointer_token(name));
      sum += fraction;
      if (const Species* s = find_species(name); s != nullptr && fraction > 0.0) {
        largest = std::max(largest, s->diameter_m);
      }
    }
    if (std::fabs(sum - 1.0) > 1e-9) {
      error(pointer, "fractions sum to " + format_number(sum) + "; allowed: 1");
    }
    return largest;
  }

  // Mean disk area (m^2) of particles drawn by number fractions whose names are valid.
  double mean_disk_area(const SpeciesFractions& fractions) const {
    double area = 0.0;
    for (const auto& [name, fraction] : fractions) {
      if (const Species* s = find_species(name)) area += fraction * disk_area(s->diameter_m);
    }
    return area;
  }

  void check_inside_domain(double low, double high, double extent, std::string_view low_key,
                           std::string_view high_key, const std::string& pointer) {
    if (high > extent) {
      error(pointer + "/" + std::string(high_key),
            format_number(high) + " m is outside the domain; allowed: <= " + format_number(extent) +
                " m");
    }
    if (high <= low) {
      error(pointer + "/" + std::string(high_key),
            "must be greater than " + std::string(low_key) + " (" + format_number(low) + " m)");
    }
  }

  // Disk area (m^2) that earlier beds (spread evenly over their regions) and the explicit
  // particles put into `region`.
  double area_placed_before(std::size_t bed_index, const Region& region) const {
    double area = 0.0;
    const auto& beds = c_.initial_particles.random_beds;
    for (std::size_t j = 0; j < bed_index; ++j) {
      const double share = overlap_area(beds[j].region, region) / region_area(beds[j].region);
      area += share * static_cast<double>(beds[j].count) * mean_disk_area(beds[j].number_fractions);
    }
    for (const ExplicitParticle& p : c_.initial_particles.particles) {
      const Species* s = find_species(p.species);
      const bool inside = p.position_m.x >= region.x_min_m && p.position_m.x <= region.x_max_m &&
                          p.position_m.y >= region.y_min_m && p.position_m.y <= region.y_max_m;
      if (s != nullptr && inside) area += disk_area(s->diameter_m);
    }
    return area;
  }

  void check_random_bed(std::size_t index) {
    const RandomBed& bed = c_.initial_particles.random_beds[index];
    const std::string pointer = "/initial_particles/random_beds/" + std::to_string(index);
    const std::size_t errors_before = errors_.size();
    const Region& region = bed.region;
    check_inside_domain(region.x_min_m, region.x_max_m, c_.domain.width_m, "x_min_m", "x_max_m",
                        pointer + "/region");
    check_inside_domain(region.y_min_m, region.y_max_m, c_.domain.height_m, "y_min_m", "y_max_m",
                        pointer + "/region");
    const double largest = check_fractions(bed.number_fractions, pointer + "/number_fractions");
    if (errors_.size() != errors_before) return;
    const double width = region.x_max_m - region.x_min_m;
    const double height = region.y_max_m - region.y_min_m;
    if (width < largest || height < largest) {
      error(pointer + "/region", "is " + format_number(width) + " m x " + format_number(height) +
                                     " m, smaller than the largest particle (" +
                                     format_number(largest) + " m)");
      return;
    }
    const std::vector<std::int64_t> counts =
        split_by_fractions(bed.count, bed.number_fractions, c_.species);
    double own_area = 0.0;
    for (std::size_t s = 0; s < c_.species.size(); ++s) {
      own_area += static_cast<double>(counts[s]) * disk_area(c_.species[s].diameter_m);
    }
    const double earlier = area_placed_before(index, region);
    const double area_fraction = (own_area + earlier) / (width * height);
    if (area_fraction > kMaxRandomBedAreaFraction) {
      const double room = kMaxRandomBedAreaFraction * width * height - earlier;
      const auto fits = static_cast<std::int64_t>(
          std::max(0.0, room / (own_area / static_cast<double>(bed.count))));
      error(pointer + "/count",
            std::to_string(bed.count) + " particles" +
                (earlier > 0.0 ? " with the earlier beds and explicit particles" : "") + " cover " +
                format_number(area_fraction) +
                " of the region's area; a random non-overlapping bed allows at most " +
                format_number(kMaxRandomBedAreaFraction) + " (about " + std::to_string(fits) +
                " particles of this bed here): enlarge the region or lower the count");
    }
  }

  bool check_explicit_position(const ExplicitParticle& p, double radius,
                               const std::string& pointer) {
    const std::array<double, 2> position = {p.position_m.x, p.position_m.y};
    const std::array<double, 2> extent = {c_.domain.width_m, c_.domain.height_m};
    const std::array<bool, 2> wraps = {periodic(Side::left), periodic(Side::bottom)};
    bool inside_all = true;
    for (std::size_t axis = 0; axis < 2; ++axis) {
      const double low = wraps[axis] ? 0.0 : radius;
      const double high = wraps[axis] ? extent[axis] : extent[axis] - radius;
      const bool inside =
          position[axis] >= low && (wraps[axis] ? position[axis] < high : position[axis] <= high);
      if (!inside) {
        error(pointer + "/position_m/" + std::to_string(axis),
              format_number(position[axis]) +
                  " m puts the particle outside the domain; allowed: " + "[" + format_number(low) +
                  ", " + format_number(high) + (wraps[axis] ? ")" : "]") + " m");
      }
      inside_all = inside_all && inside;
    }
    return inside_all;
  }

  void check_initial_particles() {
    for (std::size_t i = 0; i < c_.initial_particles.random_beds.size(); ++i)
      check_random_bed(i);
    const auto& particles = c_.initial_particles.particles;
    std::vector<Vec2> centres;
    std::vector<double> radii;
    bool all_placed = true;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const std::string pointer = "/initial_particles/particles/" + std::to_string(i);
      const Species* species = find_species(particles[i].species);
      if (species == nullptr) {
        check_species_name(particles[i].species, pointer + "/species");
        all_placed = false;
        continue;
      }
      centres.push_back(particles[i].position_m);
      radii.push_back(0.5 * species->diameter_m);
      all_placed = check_explicit_position(particles[i], radii.back(), pointer) && all_placed;
    }
    if (!all_placed) return;
    const Box box{c_.domain.width_m, c_.domain.height_m, periodic(Side::left),
                  periodic(Side::bottom)};
    for (const Overlap& overlap : find_overlaps(centres, radii, box)) {
      error("/initial_particles/particles/" + std::to_string(overlap.second),
            "overlaps /initial_particles/particles/" + std::to_string(overlap.first) +
                ": centres are " + format_number(overlap.distance_m) + " m apart, less than " +
                format_number(overlap.contact_m) + " m");
    }
  }

  void check_feed() {
    if (!c_.feed) return;
    const Feed& feed = *c_.feed;
    const std::size_t errors_before = errors_.size();
    const Boundary& side = c_.boundaries[feed.side];
    if (periodic(feed.side)) {
      error("/feed/side", "the " + std::string(side_name(feed.side)) +
                              " side is periodic; feed through a wall, inlet or outlet side");
    } else if ((side.kind == BoundaryKind::outlet &&
                side.outlet_particles == ParticleExit::remove) ||
               (side.kind == BoundaryKind::velocity_inlet &&
                side.inlet_particles == ParticleExit::remove)) {
      error("/feed/side", "the " + std::string(side_name(feed.side)) +
                              " side removes particles, so fed particles would leave at once");
    }
    const double length = side_length(c_.domain, feed.side);
    const double from = feed.from_m.value_or(0.0);
    const double to = feed.to_m.value_or(length);
    if (from >= length) {
      error("/feed/from_m", format_number(from) + " m is not on the side; allowed: < " +
                                format_number(length) + " m");
    } else if (to > length) {
      error("/feed/to_m", format_number(to) + " m is beyond the side's length; allowed: <= " +
                              format_number(length) + " m");
    }
    const double largest = check_fractions(feed.number_fractions, "/feed/number_fractions");
    if (from < length && to <= from) {
      error("/feed/to_m", "must be greater than from_m (" + format_number(from) + " m)");
    } else if (from < length && to - from < largest) {
      error("/feed/to_m", "the opening (" + format_number(to - from) +
                              " m) is narrower than the largest particle fed (" +
                              format_number(largest) + " m)");
    }
    const double inward_speed = dot(feed.velocity_m_s, inward_normal(feed.side));
    if (inward_speed <= feed.velocity_disturbance_m_s) {
      error("/feed/velocity_m_s", "the entry velocity's component into the domain (" +
                                      format_number(inward_speed) +
                                      " m/s) must exceed velocity_disturbance_m_s (" +
                                      format_number(feed.velocity_disturbance_m_s) +
                                      " m/s), so that every fed particle moves in");
    }
    if (feed.end_s && *feed.end_s <= feed.start_s) {
      error("/feed/end_s", "must be later than start_s (" + format_number(feed.start_s) + " s)");
    }
    if (feed.start_s >= c_.time.end_s) {
      error("/feed/start_s",
            "the feed starts at or after the run ends (" + format_number(c_.time.end_s) + " s)");
    }
    if (errors_.size() != errors_before) return;
    double rate = feed.particles_per_s.value_or(0.0);
    const char* rate_key =
        feed.particles_per_s ? "/feed/particles_per_s" : "/feed/mass_rate_kg_s_per_m";
    if (feed.mass_rate_kg_s_per_m) {
      double mean_mass = 0.0;
      for (const auto& [name, fraction] : feed.number_fractions) {
        if (const Species* s = find_species(name)) {
          mean_mass += fraction * sphere_mass(s->diameter_m, s->density_kg_m3);
        }
      }
      rate = feed_particles_per_s(*feed.mass_rate_kg_s_per_m, to - from, mean_mass);
    }
    // Fed particles leave the opening at the inward entry speed; they cannot cover more of the
    // stream they form than a random bed may cover of its region.
    const double capacity = kMaxRandomBedAreaFraction * (to - from) * inward_speed /
                            mean_disk_area(feed.number_fractions);
    if (rate > capacity) {
      error(rate_key, "feeds " + format_number(rate) + " particles per second, more than the " +
                          format_number(std::floor(capacity)) + " that an opening of " +
                          format_number(to - from) + " m at an entry speed of " +
                          format_number(inward_speed) +
                          " m/s can take; widen the opening or raise the entry speed");
    }
    const double feed_end = std::min(feed.end_s.value_or(c_.time.end_s), c_.time.end_s);
    fed_particles_ = rate * (feed_end - feed.start_s);
  }

  // `default_interval` is the member's default: an interval left at it may have been left out
  // (the whole output section may be absent), so the error then points at the time step, which
  // the case does give.
  void check_interval(double interval, const std::string& pointer, double default_interval) {
    const Time& time = c_.time;
    if (interval < time.dt_s && interval == default_interval) {
      const std::string member = pointer.substr(1, pointer.find('/', 1) - 1) + "." +
                                 pointer.substr(pointer.rfind('/') + 1);
      error("/time/dt_s", format_number(time.dt_s) + " s is longer than " + member + " (" +
                              format_number(interval) + " s, the default); allowed: " + member +
                              " >= time.dt_s, so give " + member + " too");
      return;
    }
    if (interval < time.dt_s) {
      error(pointer, "is shorter than the time step; allowed: >= time.dt_s (" +
                         format_number(time.dt_s) + " s)");
      return;
    }
    const double count = std::floor(time.end_s / interval);
    if (count > static_cast<double>(limits_.max_snapshots)) {
      error(pointer,
            "would write " + format_number(count) + " files over the run; allowed: at most " +
                std::to_string(limits_.max_snapshots) + " (interval >= " +
                format_number(time.end_s / static_cast<double>(limits_.max_snapshots)) + " s)");
    }
  }

  void check_time_and_output() {
    const Time& time = c_.time;
    if (time.end_s > limits_.max_end_time_s) {
      error("/time/end_s", format_number(time.end_s) + " s exceeds the limit; allowed: <= " +
                               format_number(limits_.max_end_time_s) + " s");
    }
    if (time.dt_s > time.end_s) {
      error("/time/dt_s", "is longer than the run (end_s = " + format_number(time.end_s) + " s)");
      return;
    }
    const double steps = step_count_as_double(time);
    if (steps > static_cast<double>(limits_.max_steps)) {
      error("/time/dt_s",
            "the run would take " + format_number(steps) + " steps; allowed: at most " +
                std::to_string(limits_.max_steps) + " (dt_s >= " +
                format_number(time.end_s / static_cast<double>(limits_.max_steps)) + " s)");
    }
    check_interval(c_.output.snapshot_interval_s, "/output/snapshot_interval_s",
                   Output{}.snapshot_interval_s);
    check_interval(c_.output.checkpoint_interval_s, "/output/checkpoint_interval_s",
                   Output{}.checkpoint_interval_s);
    const double series_interval = series_interval_s(c_);
    if (series_interval < time.dt_s) {
      error("/diagnostics/interval_s", "is shorter than the time step; allowed: >= time.dt_s (" +
                                           format_number(time.dt_s) + " s)");
    } else if (time.end_s / series_interval > kMaxSeriesRecords) {
      error("/diagnostics/interval_s",
            "would record " + format_number(std::floor(time.end_s / series_interval)) +
                " times; allowed: at most " + format_number(kMaxSeriesRecords) +
                " (interval >= " + format_number(time.end_s / kMaxSeriesRecords) + " s)");
    }
  }

  void check_particle_limit() {
    std::int64_t initial = static_cast<std::int64_t>(c_.initial_particles.particles.size());
    for (const RandomBed& bed : c_.initial_particles.random_beds)
      initial += bed.count;
    const auto limit = static_cast<double>(limits_.max_particles);
    if (static_cast<double>(initial) > limit) {
      error("/initial_particles", std::to_string(initial) +
                                      " initial particles exceed the limit; allowed: at most " +
                                      std::to_string(limits_.max_particles));
      return;
    }
    if (static_cast<double>(initial) + fed_particles_ > limit) {
      const char* rate_key =
          c_.feed->particles_per_s ? "/feed/particles_per_s" : "/feed/mass_rate_kg_s_per_m";
      error(rate_key, "the feed would bring the particle count to " +
                          format_number(std::round(static_cast<double>(initial) + fed_particles_)) +
                          "; allowed: at most " + std::to_string(limits_.max_particles) +
                          " particles over the run");
    }
  }

  const Case& c_;
  const CaseLimits& limits_;
  std::vector<CaseError> errors_;
  double fed_particles_ = 0.0;
};

ContactParameters resolved(const ContactOverride& override_, const ContactParameters& base) {
  return {override_.restitution.value_or(base.restitution),
          override_.friction.value_or(base.friction),
          override_.tangential_restitution.value_or(base.tangential_restitution)};
}

void fill_override(ContactOverride& override_, const ContactParameters& base) {
  const ContactParameters full = resolved(override_, base);
  override_ = {full.restitution, full.friction, full.tangential_restitution};
}

}  // namespace

double side_length(const Domain& domain, Side side) {
  return side == Side::left || side == Side::right ? domain.height_m : domain.width_m;
}

void resolve_dependent_defaults(Case& c, bool coupling_mode_given) {
  if (!c.gas && !coupling_mode_given) c.coupling.mode = CouplingMode::none;
  const auto fill_single_species = [&c](SpeciesFractions& fractions) {
    if (fractions.empty() && c.species.size() == 1) fractions = {{c.species.front().name, 1.0}};
  };
  for (RandomBed& bed : c.initial_particles.random_beds)
    fill_single_species(bed.number_fractions);
  if (c.feed) {
    fill_single_species(c.feed->number_fractions);
    if (!c.feed->from_m) c.feed->from_m = 0.0;
    if (!c.feed->to_m) c.feed->to_m = side_length(c.domain, c.feed->side);
  }
  for (PairOverride& pair : c.collisions.pair_overrides) {
    fill_override(pair.contact, c.collisions.particle_particle);
  }
  for (WallOverride& wall : c.collisions.wall_overrides) {
    fill_override(wall.contact, c.collisions.particle_wall);
  }
}

std::vector<CaseError> validate_case(const Case& c, const CaseLimits& limits) {
  return Checker(c, limits).run();
}

std::vector<std::int64_t> split_by_fractions(std::int64_t count, const SpeciesFractions& fractions,
                                             const std::vector<Species>& species) {
  std::vector<std::int64_t> counts(species.size(), 0);
  std::vector<std::pair<double, std::size_t>> remainders;
  std::int64_t assigned = 0;
  for (std::size_t s = 0; s < species.size(); ++s) {
    double fraction = 0.0;
    for (const auto& [name, value] : fractions) {
      if (name == species[s].name) fraction = value;
    }
    const double exact = fraction * static_cast<double>(count);
    counts[s] = static_cast<std::int64_t>(std::floor(exact));
    assigned += counts[s];
    remainders.emplace_back(exact - std::floor(exact), s);
  }
  std::stable_sort(remainders.begin(), remainders.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t k = 0; assigned < count && k < remainders.size(); ++k, ++assigned) {
    ++counts[remainders[k].second];
  }
  return counts;
}

double series_interval_s(const Case& c) {
  if (c.diagnostics.interval_s) return *c.diagnostics.interval_s;
  constexpr double kDefault_s = 1e-3;
  constexpr double kDefaultMostRecords = 1e5;
  return std::max({kDefault_s, c.time.dt_s, c.time.end_s / kDefaultMostRecords});
}

}  // namespace riser
