#pragma once

// The study file as written (study.hpp has the format), described once for the case's visitors
// (sim/case/field_visitor.hpp): the reader checks its structure and names every problem by its
// JSON pointer as the case reader does, and the schema writer gives its JSON Schema
// (configs/study.schema.json, GET /api/v1/study-schema). What needs the base case (the members'
// cases, the axes' pointers, the window against each member's end) is checked in study.cpp.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/case/field_visitor.hpp"

namespace riser {

struct StudyBaseFile {
  std::string preset;          // empty: none
  std::string overrides_json;  // a merge patch of the preset; empty: none
  std::string case_json;       // a full case; empty: none
};

struct StudyMemberFile {
  std::string name;
  std::string patch_json;
};

struct StudyAxisFile {
  std::string pointer;
  std::vector<std::string> values_json;
};

struct StudyWindowFile {
  double from_s = 0.0;
  double to_s = 0.0;
};

struct StudyFile {
  std::string name;
  std::string description;
  StudyBaseFile base;
  std::vector<StudyMemberFile> members;
  std::vector<StudyAxisFile> axes;
  std::int64_t seeds = 1;
  std::int64_t first_seed = 1;
  bool has_window = false;
  StudyWindowFile window;
};

// `max_seeds`, the deployment's limit, bounds `seeds`.
void describe_study(spec::FieldVisitor& v, StudyFile& study, std::int64_t max_seeds = 100);

// The JSON Schema (draft 2020-12) of a study file, as configs/study.schema.json holds it.
std::string study_json_schema();

}  // namespace riser
