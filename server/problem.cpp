#include "server/problem.hpp"

#include <nlohmann/json.hpp>

#include "server/json_text.hpp"

namespace riser::server {

Response problem(int status, const std::string& kind, const std::string& title,
                 const std::string& detail, const std::vector<FieldProblem>& errors) {
  nlohmann::ordered_json body{
      {"type", "/problems/" + kind}, {"title", title}, {"status", status}, {"detail", detail}};
  if (!errors.empty()) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const FieldProblem& error : errors) {
      const char* key = error.where == FieldProblem::Where::body    ? "pointer"
                        : error.where == FieldProblem::Where::query ? "parameter"
                                                                    : "header";
      list.push_back({{key, error.name}, {"detail", error.detail}});
    }
    body["errors"] = std::move(list);
  }
  Response response;
  response.status = status;
  response.content_type = "application/problem+json";
  response.body = json_text(body, 2) + "\n";
  return response;
}

}  // namespace riser::server
