// The transport-free API (server/api*.cpp): the OpenAPI document describes exactly the routes
// the router serves; static files cannot escape the web directory (dot segments, symlinks);
// a configured token is required on every mutating request and only there; and submission
// errors name each offending field by its JSON pointer (RFC 9457 problem details).

#include "server/api.hpp"
#include "server/in_process_executor.hpp"
#include "tests/support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

namespace riser::server {
namespace {

namespace fs = std::filesystem;
using riser::test::fresh_directory;
using Json = nlohmann::json;

Request request(std::string method, std::string path, std::string body = "") {
  Request r;
  r.method = std::move(method);
  r.path = std::move(path);
  r.body = std::move(body);
  r.headers["content-type"] = "application/json";
  return r;
}

struct Fixture {
  explicit Fixture(const std::string& name, ApiConfig config = {})
      : runs({.data_dir = fresh_directory(name) / "data",
              .workers = 1,
              .queue_limit = 2,
              .executor = in_process_executor()}),
        api(runs, metrics, std::move(config)) {}
  RunManager runs;
  Metrics metrics;
  Api api;
};

TEST(Api, TheOpenApiDocumentDescribesExactlyTheRoutes) {
  Fixture f("openapi");
  const Json document = Json::parse(openapi_document());
  EXPECT_EQ(document["openapi"].get<std::string>().substr(0, 3), "3.1");
  std::set<std::pair<std::string, std::string>> described, served;
  for (const auto& [path, operations] : document["paths"].items()) {
    for (const auto& [method, operation] : operations.items()) {
      if (method == "parameters") continue;
      std::string upper = method;
      for (char& c : upper)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      described.emplace(path, upper);
      EXPECT_TRUE(operation.contains("operationId")) << path << " " << method;
    }
  }
  for (const Router::Route& route : f.api.router().routes())
    served.emplace(route.pattern, route.method);
  served.emplace("/api/v1/runs/{id}/stream", "GET");  // the WebSocket upgrade
  EXPECT_EQ(described, served);
}

TEST(Api, StaticFilesStayInsideTheWebDirectory) {
  const fs::path root = fresh_directory("web");
  fs::create_directories(root / "web" / "js");
  std::ofstream(root / "web" / "index.html") << "<html></html>";
  std::ofstream(root / "web" / "js" / "app.js") << "export {};";
  std::ofstream(root / "secret.txt") << "secret";
  fs::create_symlink(root / "secret.txt", root / "web" / "link.txt");
  ApiConfig config;
  config.web_dir = root / "web";
  Fixture f("web_api", config);
  const Response index = f.api.handle(request("GET", "/"));
  EXPECT_EQ(index.status, 200);
  EXPECT_EQ(index.content_type, "text/html; charset=utf-8");
  EXPECT_EQ(f.api.handle(request("GET", "/js/app.js")).content_type,
            "text/javascript; charset=utf-8");
  for (const char* path : {"/../secret.txt", "/js/../../secret.txt", "/./index.html", "/js//app.js",
                           "/link.txt", "/js\\..\\..\\secret.txt", "/missing"}) {
    const Response response = f.api.handle(request("GET", path));
    EXPECT_EQ(response.status, 404) << path;
    EXPECT_TRUE(response.file.empty()) << path;
  }
  EXPECT_EQ(f.api.handle(request("POST", "/index.html")).status, 404);
}

TEST(Api, ATokenIsRequiredOnMutatingRequestsOnly) {
  ApiConfig config;
  config.token = "0123456789abcdef";
  Fixture f("token", config);
  Request submit = request("POST", "/api/v1/runs", R"({"preset": "nope"})");
  const Response refused = f.api.handle(submit);
  EXPECT_EQ(refused.status, 401);
  EXPECT_EQ(refused.content_type, "application/problem+json");
  submit.headers["authorization"] = "Bearer 0123456789abcdeX";
  EXPECT_EQ(f.api.handle(submit).status, 401);
  submit.headers["authorization"] = "Bearer 0123456789abcdef";
  EXPECT_EQ(f.api.handle(submit).status, 422);  // past the token, to validation
  EXPECT_EQ(f.api.handle(request("DELETE", "/api/v1/runs/run-000001")).status, 401);
  EXPECT_EQ(f.api.handle(request("GET", "/api/v1/runs")).status, 200);
  EXPECT_EQ(f.metrics.responses_by_status[401].load(), 3u);
}

std::vector<std::string> pointers(const Response& response) {
  std::vector<std::string> found;
  const Json body = Json::parse(response.body);
  for (const Json& error : body.value("errors", Json::array()))
    found.push_back(error.value("pointer", error.value("parameter", error.value("header", ""))));
  return found;
}

TEST(Api, SubmissionErrorsNameEveryField) {
  Fixture f("submit");
  const auto submit = [&](const std::string& body) {
    return f.api.handle(request("POST", "/api/v1/runs", body));
  };
  Response r = submit(R"({"preset": "inelastic", "overrides": {"time": {"end_s": -1},
                          "seed": "x"}})");
  EXPECT_EQ(r.status, 422);
  EXPECT_EQ(Json::parse(r.body)["type"], "/problems/invalid-case");
  std::vector<std::string> found = pointers(r);
  EXPECT_NE(std::find(found.begin(), found.end(), "/overrides/time/end_s"), found.end());
  EXPECT_NE(std::find(found.begin(), found.end(), "/overrides/seed"), found.end());
  r = submit(R"({"case": {"name": "x"}, "colour": 1})");
  EXPECT_EQ(r.status, 422);
  found = pointers(r);
  EXPECT_NE(std::find(found.begin(), found.end(), "/colour"), found.end());
  EXPECT_EQ(pointers(submit(R"({"preset": "no-such"})")), std::vector<std::string>{"/preset"});
  EXPECT_EQ(submit("{").status, 400);
  EXPECT_EQ(submit("[1]").status, 422);
  EXPECT_EQ(submit(R"({"preset": "inelastic", "case": {}})").status, 422);
  Request typed = request("POST", "/api/v1/runs", R"({"preset": "inelastic"})");
  typed.headers["content-type"] = "application/x-www-form-urlencoded";
  EXPECT_EQ(f.api.handle(typed).status, 415);
  EXPECT_EQ(f.api.handle(request("GET", "/api/v1/runs/run-000404")).status, 404);
  Request listing = request("GET", "/api/v1/runs");
  listing.query = {{"limit", "0"}, {"state", "running,sleeping"}, {"page_token", "zzz"}};
  r = f.api.handle(listing);
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(pointers(r), (std::vector<std::string>{"limit", "state", "page_token"}));
}

}  // namespace
}  // namespace riser::server
