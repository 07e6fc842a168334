#pragma once

// Contact coefficients resolved for every species pair and for each species against the walls,
// from the case's defaults and overrides, so that a collision looks them up in O(1).

#include <cstdint>
#include <vector>

#include "sim/case/case.hpp"
#include "sim/models/collision/collision_operator.hpp"

namespace riser {

class ContactTable {
 public:
  explicit ContactTable(const Case& c);

  const ContactCoefficients& pair(std::uint8_t a, std::uint8_t b) const {
    return pairs_[static_cast<std::size_t>(a) * species_ + b];
  }
  const ContactCoefficients& wall(std::uint8_t species) const { return walls_[species]; }

  // False when no contact has friction: no tangential impulse can arise, so spins never change.
  bool any_friction() const;

 private:
  std::size_t species_;
  std::vector<ContactCoefficients> pairs_;
  std::vector<ContactCoefficients> walls_;
};

}  // namespace riser
