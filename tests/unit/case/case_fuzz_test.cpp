// Bad input never crashes the case reader (sim/case/case_json.cpp): seeded random mutations of
// every preset either validate or give errors, and every error's JSON pointer names a place in
// the document (the value itself, or the object a missing member belongs in).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"
#include "sim/core/rng.hpp"

namespace riser {
namespace {

using Json = nlohmann::ordered_json;

// Every JSON pointer of a document's values.
void collect_pointers(const Json& value, const std::string& pointer,
                      std::vector<std::string>& out) {
  out.push_back(pointer);
  if (value.is_object()) {
    for (const auto& [key, child] : value.items()) {
      std::string token;
      for (const char c : key)
        token += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
      collect_pointers(child, pointer + "/" + token, out);
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      collect_pointers(value[i], pointer + "/" + std::to_string(i), out);
    }
  }
}

Json random_value(Rng& rng) {
  switch (rng.next() % 9) {
    case 0:
      return nullptr;
    case 1:
      return -1.0e300 * rng.uniform();
    case 2:
      return static_cast<std::int64_t>(rng.next() >> 1);
    case 3:
      return "text";
    case 4:
      return Json::array({1, "a", nullptr});
    case 5:
      return Json::object({{"kind", "wall"}, {"unknown", 1}});
    case 6:
      return rng.uniform() < 0.5;
    case 7:
      return 0;
    default:
      return rng.uniform(-10.0, 10.0);
  }
}

bool pointer_names_a_place(const Json& document, const std::string& pointer) {
  if (pointer.empty()) return true;
  const Json::json_pointer path(pointer);
  if (document.contains(path)) return true;
  return document.contains(path.parent_pointer());  // a missing member of an existing object
}

TEST(CaseFuzz, RandomMutationsOfEveryPresetNeverCrashAndPointAtTheirPlace) {
  Rng rng(2026, 0);
  int invalid = 0;
  for (const Preset& preset : presets()) {
    const Json original = Json::parse(preset.json);
    std::vector<std::string> pointers;
    collect_pointers(original, "", pointers);
    for (int k = 0; k < 300; ++k) {
      Json mutated = original;
      for (int m = 0; m < 1 + static_cast<int>(rng.next() % 3); ++m) {
        const std::string& target = pointers[rng.next() % pointers.size()];
        if (target.empty()) continue;
        const Json::json_pointer path(target);
        if (!mutated.contains(path)) continue;
        if (rng.uniform() < 0.2) {
          Json& parent = mutated[path.parent_pointer()];
          if (parent.is_object()) parent.erase(path.back());
        } else {
          mutated[path] = random_value(rng);
        }
      }
      const std::string text = mutated.dump();
      CaseParseResult result;
      ASSERT_NO_THROW(result = parse_case(text)) << text;
      ASSERT_TRUE(result.ok() || !result.errors.empty()) << text;
      if (!result.ok()) ++invalid;
      for (const CaseError& error : result.errors) {
        EXPECT_TRUE(pointer_names_a_place(mutated, error.pointer)) << error.to_string() << "\n"
                                                                   << text;
        EXPECT_FALSE(error.message.empty());
      }
    }
  }
  EXPECT_GT(invalid, 1000);  // the mutations do break the cases
}

}  // namespace
}  // namespace riser
