#pragma once

#include "sim/case/case.hpp"
#include "sim/case/field_visitor.hpp"

namespace riser {

// The one description of the case file: every key, with its rule, unit, default and meaning.
void describe_case(spec::FieldVisitor& visitor, Case& c);

}  // namespace riser
