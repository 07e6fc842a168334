// The study file's description (sim/study/study_description.cpp): the checked-in
// configs/study.schema.json is the one the description gives, the schema states the rules the
// reader applies (required members, ranges, a base of one kind), and every study of
// configs/studies/ reads without an error.

#include "sim/study/study_description.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/study/study.hpp"

namespace riser {
namespace {

std::string file_text(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(StudySchema, CheckedInSchemaMatchesTheCode) {
  const std::filesystem::path path =
      std::filesystem::path(RISER_SOURCE_DIR) / "configs" / "study.schema.json";
  ASSERT_TRUE(std::filesystem::exists(path)) << "configs/study.schema.json is missing";
  EXPECT_EQ(file_text(path), study_json_schema())
      << "configs/study.schema.json is stale: regenerate it with "
         "`riser schema study > configs/study.schema.json`";
}

TEST(StudySchema, StatesTheReadersRules) {
  const nlohmann::json schema = nlohmann::json::parse(study_json_schema());
  EXPECT_EQ(schema["$id"], "urn:riser:study:1");
  EXPECT_EQ(schema["required"], nlohmann::json::array({"name", "base"}));
  EXPECT_EQ(schema["additionalProperties"], false);
  const nlohmann::json& properties = schema["properties"];
  EXPECT_EQ(properties["seeds"]["minimum"], 1);
  EXPECT_EQ(properties["seeds"]["maximum"], 100);
  EXPECT_EQ(properties["name"]["minLength"], 1);
  EXPECT_EQ(properties["members"]["minItems"], 1);
  EXPECT_EQ(properties["axes"]["items"]["properties"]["values"]["minItems"], 1);
  // A base is a preset (with overrides) or a case, not both.
  EXPECT_TRUE(properties["base"]["allOf"][0].contains("oneOf")) << properties["base"].dump();
}

TEST(StudySchema, EveryStudyOfTheConfigsReads) {
  int read = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(RISER_SOURCE_DIR) / "configs" / "studies")) {
    const StudyParseResult parsed = parse_study(file_text(entry.path()));
    EXPECT_TRUE(parsed.ok()) << entry.path() << ": "
                             << (parsed.ok() ? "" : parsed.errors.front().to_string());
    ++read;
  }
  EXPECT_GE(read, 6);
}

}  // namespace
}  // namespace riser
