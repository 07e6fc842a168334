// The router (server/router.cpp): patterns with {name} segments, 405 with Allow for a known path
// and another method, 404 (or the fallback) for unknown paths, as problem+json.

#include "server/router.hpp"

#include <gtest/gtest.h>

namespace riser::server {
namespace {

Response echo(const std::string& what) {
  Response response;
  response.body = what;
  return response;
}

Router sample() {
  Router router;
  router.add("GET", "/api/v1/runs/{id}",
             [](const Request&, const PathParams& p) { return echo("get " + p.at("id")); });
  router.add("DELETE", "/api/v1/runs/{id}",
             [](const Request&, const PathParams& p) { return echo("delete " + p.at("id")); });
  router.add("POST", "/api/v1/runs/{id}/pause",
             [](const Request&, const PathParams& p) { return echo("pause " + p.at("id")); });
  return router;
}

Request request(std::string method, std::string path) {
  Request r;
  r.method = std::move(method);
  r.path = std::move(path);
  return r;
}

TEST(Router, PatternsBindTheirSegments) {
  const Router router = sample();
  EXPECT_EQ(router.route(request("GET", "/api/v1/runs/run-000007")).body, "get run-000007");
  EXPECT_EQ(router.route(request("DELETE", "/api/v1/runs/r")).body, "delete r");
  EXPECT_EQ(router.route(request("POST", "/api/v1/runs/r/pause")).body, "pause r");
}

TEST(Router, AnotherMethodIs405WithAllow) {
  const Response response = sample().route(request("PUT", "/api/v1/runs/r"));
  EXPECT_EQ(response.status, 405);
  EXPECT_EQ(response.content_type, "application/problem+json");
  ASSERT_EQ(response.headers.size(), 1u);
  EXPECT_EQ(response.headers[0].first, "Allow");
  EXPECT_EQ(response.headers[0].second, "GET, DELETE");
}

TEST(Router, UnknownPathsAre404OrTheFallback) {
  Router router = sample();
  EXPECT_EQ(router.route(request("GET", "/api/v1/runs/r/nothing")).status, 404);
  EXPECT_EQ(router.route(request("GET", "/api/v1/runs/")).status, 404);  // empty id
  EXPECT_EQ(router.route(request("GET", "/api/v1/runs")).status, 404);
  router.fallback([](const Request&, const PathParams&) { return echo("static"); });
  EXPECT_EQ(router.route(request("GET", "/index.html")).body, "static");
}

}  // namespace
}  // namespace riser::server
