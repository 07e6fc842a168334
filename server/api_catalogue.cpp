// The catalogue of the API: the preset cases, the JSON Schema of a case and the OpenAPI document
// of the API itself.

#include "server/api.hpp"
#include "server/api_support.hpp"
#include "server/problem.hpp"
#include "sim/case/case_json.hpp"
#include "sim/case/presets.hpp"
#include "sim/study/study_description.hpp"

namespace riser::server {

using Json = ApiJson;

Response Api::presets() const {
  Json list = Json::array();
  for (const Preset& preset : riser::presets()) {
    const CaseParseResult parsed = parse_case(preset.json);
    list.push_back({{"name", preset.name},
                    {"group", preset.group},
                    {"description", parsed.ok() ? parsed.value->description : ""},
                    {"href", "/api/v1/presets/" + std::string(preset.name)}});
  }
  Response response;
  response.body = json_text(Json{{"presets", list}}, 2) + "\n";
  return response;
}

Response Api::preset(const PathParams& params) const {
  const std::string& name = params.at("name");
  const Preset* preset = find_preset(name);
  if (preset == nullptr)
    return problem(404, "preset-not-found", "No such preset",
                   "there is no preset \"" + name + "\" (see /api/v1/presets)");
  const CaseParseResult parsed = parse_case(preset->json);
  if (!parsed.ok())
    return problem(500, "internal", "Internal error", "preset " + name + " does not validate");
  Response response;
  response.body = write_case_json(*parsed.value);
  return response;
}

Response Api::schema() const {
  Response response;
  response.content_type = "application/schema+json";
  response.body = case_json_schema();
  return response;
}

Response Api::study_schema() const {
  Response response;
  response.content_type = "application/schema+json";
  response.body = study_json_schema();
  return response;
}

Response Api::openapi() const {
  Response response;
  response.body = std::string(openapi_document());
  return response;
}

}  // namespace riser::server
