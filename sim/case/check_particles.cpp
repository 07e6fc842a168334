// The checks of the particles placed and fed: random beds that must fit their region, explicit
// particles inside the domain and apart, the feed's side, opening, entry velocity and rate, and
// the return opening of a closed loop.

#include "sim/case/case_checks.hpp"

#include <algorithm>
#include <cmath>

#include "sim/case/species_split.hpp"
#include "sim/models/feed/feed_rate.hpp"
#include "sim/particles/overlap_check.hpp"

namespace riser::case_checks {

using spec::format_number;
using spec::in_quotes;

namespace {

double overlap_area(const Region& a, const Region& b) {
  const double w = std::min(a.x_max_m, b.x_max_m) - std::max(a.x_min_m, b.x_min_m);
  const double h = std::min(a.y_max_m, b.y_max_m) - std::max(a.y_min_m, b.y_min_m);
  return w > 0.0 && h > 0.0 ? w * h : 0.0;
}

double region_area(const Region& r) {
  return (r.x_max_m - r.x_min_m) * (r.y_max_m - r.y_min_m);
}

}  // namespace

double CaseChecks::area_placed_before(std::size_t bed_index, const Region& region) const {
  double area = 0.0;
  const auto& beds = c_.initial_particles.random_beds;
  for (std::size_t j = 0; j < bed_index; ++j) {
    const double share = overlap_area(beds[j].region, region) / region_area(beds[j].region);
    area += share * static_cast<double>(bed_particle_count(beds[j], c_.species)) *
            mean_disk_area(beds[j].number_fractions);
  }
  for (const ExplicitParticle& p : c_.initial_particles.particles) {
    const Species* s = find_species(p.species);
    const bool inside = p.position_m.x >= region.x_min_m && p.position_m.x <= region.x_max_m &&
                        p.position_m.y >= region.y_min_m && p.position_m.y <= region.y_max_m;
    if (s != nullptr && inside) area += disk_area(s->diameter_m);
  }
  return area;
}

void CaseChecks::check_random_bed(std::size_t index) {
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
  const std::int64_t count = bed_particle_count(bed, c_.species);
  const std::string count_pointer = pointer + (bed.count ? "/count" : "/mass_kg_per_m");
  const double per_particle = mean_mass_per_depth(bed.number_fractions, c_.species);
  if (!bed.count && (count < 1 || count > kMaxBedParticles)) {
    // The bed holds the nearest whole number of particles: [0.5, N + 0.5) of them round to 1..N.
    error(
        count_pointer,
        "is " + std::to_string(count) + " particles of " + format_number(per_particle) +
            " kg/m each; allowed: a mass that rounds to 1 to " + std::to_string(kMaxBedParticles) +
            " particles, [" + format_number(0.5 * per_particle) + ", " +
            format_number((static_cast<double>(kMaxBedParticles) + 0.5) * per_particle) + ") kg/m");
    return;
  }
  const std::vector<std::int64_t> counts =
      split_by_fractions(count, bed.number_fractions, c_.species);
  double own_area = 0.0;
  for (std::size_t s = 0; s < c_.species.size(); ++s) {
    own_area += static_cast<double>(counts[s]) * disk_area(c_.species[s].diameter_m);
  }
  const double earlier = area_placed_before(index, region);
  const double area_fraction = (own_area + earlier) / (width * height);
  if (area_fraction > kMaxRandomBedAreaFraction) {
    const double room = kMaxRandomBedAreaFraction * width * height - earlier;
    const auto fits =
        static_cast<std::int64_t>(std::max(0.0, room / (own_area / static_cast<double>(count))));
    error(
        count_pointer,
        std::to_string(count) + " particles" +
            (earlier > 0.0 ? " with the earlier beds and explicit particles" : "") + " cover " +
            format_number(area_fraction) +
            " of the region's area; a random non-overlapping bed allows at most " +
            format_number(kMaxRandomBedAreaFraction) + " (about " + std::to_string(fits) +
            " particles of this bed here" +
            (bed.count ? std::string()
                       : ", " + format_number(static_cast<double>(fits) * per_particle) + " kg/m") +
            "): enlarge the region or lower the " + (bed.count ? "count" : "mass"));
  }
}

bool CaseChecks::check_explicit_position(const ExplicitParticle& p, double radius,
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

void CaseChecks::check_initial_particles() {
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

void CaseChecks::check_opening(const EntryOpening& opening, double largest,
                               const std::string& pointer) {
  const Boundary& side = c_.boundaries[opening.side];
  if (periodic(opening.side)) {
    error(pointer + "/side", "the " + std::string(side_name(opening.side)) +
                                 " side is periodic; particles enter through a wall, inlet or "
                                 "outlet side");
  } else if (removes_as_outlet(side) || (side.kind == BoundaryKind::velocity_inlet &&
                                         side.inlet_particles == ParticleExit::remove)) {
    error(pointer + "/side", "the " + std::string(side_name(opening.side)) +
                                 " side removes particles, so they would leave at once");
  }
  const double length = side_length(c_.domain, opening.side);
  if (opening.from_m >= length) {
    error(pointer + "/from_m", format_number(opening.from_m) +
                                   " m is not on the side; allowed: < " + format_number(length) +
                                   " m");
  } else if (opening.to_m > length) {
    error(pointer + "/to_m",
          format_number(opening.to_m) +
              " m is beyond the side's length; allowed: <= " + format_number(length) + " m");
  }
  if (opening.from_m < length && opening.to_m <= opening.from_m) {
    error(pointer + "/to_m",
          "must be greater than from_m (" + format_number(opening.from_m) + " m)");
  } else if (opening.from_m < length && opening.to_m - opening.from_m < largest) {
    error(pointer + "/to_m", "the opening (" + format_number(opening.to_m - opening.from_m) +
                                 " m) is narrower than the largest particle that enters (" +
                                 format_number(largest) + " m)");
  }
  const double inward_speed = dot(opening.velocity_m_s, inward_normal(opening.side));
  if (inward_speed <= opening.velocity_disturbance_m_s) {
    error(pointer + "/velocity_m_s", "the entry velocity's component into the domain (" +
                                         format_number(inward_speed) +
                                         " m/s) must exceed velocity_disturbance_m_s (" +
                                         format_number(opening.velocity_disturbance_m_s) +
                                         " m/s), so that every particle moves in");
  }
}

void CaseChecks::check_solids_return() {
  if (!c_.solids_return) return;
  const SolidsReturn& back = *c_.solids_return;
  const double length = side_length(c_.domain, back.side);
  check_opening({.side = back.side,
                 .from_m = back.from_m.value_or(0.0),
                 .to_m = back.to_m.value_or(length),
                 .velocity_m_s = back.velocity_m_s,
                 .velocity_disturbance_m_s = back.velocity_disturbance_m_s},
                largest_diameter(), "/solids_return");
  const bool outlet_removes = std::any_of(kAllSides.begin(), kAllSides.end(), [this](Side side) {
    return removes_as_outlet(c_.boundaries[side]);
  });
  if (!outlet_removes) {
    error("/solids_return",
          "no outlet side removes particles, so none would return; give a "
          "side of kind \"outlet\" with particles \"remove\"");
  }
}

double CaseChecks::check_feed() {
  if (!c_.feed) return 0.0;
  const Feed& feed = *c_.feed;
  const std::size_t errors_before = errors_.size();
  const double length = side_length(c_.domain, feed.side);
  const double from = feed.from_m.value_or(0.0);
  const double to = feed.to_m.value_or(length);
  const double largest = check_fractions(feed.number_fractions, "/feed/number_fractions");
  check_opening({.side = feed.side,
                 .from_m = from,
                 .to_m = to,
                 .velocity_m_s = feed.velocity_m_s,
                 .velocity_disturbance_m_s = feed.velocity_disturbance_m_s},
                largest, "/feed");
  const double inward_speed = dot(feed.velocity_m_s, inward_normal(feed.side));
  if (feed.end_s && *feed.end_s <= feed.start_s) {
    error("/feed/end_s", "must be later than start_s (" + format_number(feed.start_s) + " s)");
  }
  if (feed.start_s >= c_.time.end_s) {
    error("/feed/start_s",
          "the feed starts at or after the run ends (" + format_number(c_.time.end_s) + " s)");
  }
  if (errors_.size() != errors_before) return 0.0;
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
  return rate * (feed_end - feed.start_s);
}

}  // namespace riser::case_checks
