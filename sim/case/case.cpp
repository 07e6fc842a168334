#include "sim/case/case.hpp"

#include <utility>

namespace riser {

const Boundary& Boundaries::operator[](Side side) const {
  switch (side) {
    case Side::left:
      return left;
    case Side::right:
      return right;
    case Side::bottom:
      return bottom;
    case Side::top:
      return top;
  }
  return left;
}

Boundary& Boundaries::operator[](Side side) {
  return const_cast<Boundary&>(std::as_const(*this)[side]);
}

}  // namespace riser
