// The cross-site checks (server/request_origin.cpp): which Host headers riserd answers (IP
// literals, localhost, --allow-host names; a DNS name otherwise is what rebinding sends), and
// which changes and stream handshakes a page of another site could have made a browser send
// (foreign or null Origin, Sec-Fetch-Site cross-site, a form or text body), as the OWASP CSRF
// prevention cheat sheet and the WHATWG Fetch standard's CORS-safelisted types describe them.

#include "server/request_origin.hpp"

#include <gtest/gtest.h>

namespace riser::server {
namespace {

Request request(std::string method, std::map<std::string, std::string> headers,
                std::string body = "") {
  Request r;
  r.method = std::move(method);
  r.path = "/api/v1/runs/run-000001/cancel";
  r.headers = std::move(headers);
  r.body = std::move(body);
  return r;
}

int status(const std::optional<Response>& refused) {
  return refused ? refused->status : 0;
}

TEST(RequestOrigin, EveryMethodButGetHeadAndOptionsChangesSomething) {
  for (const char* method : {"POST", "DELETE", "PUT", "PATCH"})
    EXPECT_TRUE(is_mutating(method)) << method;
  for (const char* method : {"GET", "HEAD", "OPTIONS"})
    EXPECT_FALSE(is_mutating(method)) << method;
}

TEST(RequestOrigin, HostsAreIpLiteralsLocalhostOrAllowedNames) {
  const std::vector<std::string> allowed = {"riser.lab.example"};
  for (const char* host :
       {"127.0.0.1", "127.0.0.1:8080", "10.1.2.3:80", "[::1]:8080", "[::1]", "localhost",
        "LocalHost:8080", "viewer.localhost:1", "riser.lab.example", "RISER.lab.example:8080"})
    EXPECT_TRUE(is_allowed_host(host, allowed)) << host;
  for (const char* host : {"attacker.example", "attacker.example:8080", "127.0.0.1.nip.io",
                           "localhost.attacker.example", "", ":8080", "[::1", "[zz]:80",
                           "127.0.0.1:http", "127.0.0.1:123456", "lab.example"})
    EXPECT_FALSE(is_allowed_host(host, allowed)) << host;
}

TEST(RequestOrigin, ARebindingHostIsRefusedOnEveryMethod) {
  for (const char* method : {"GET", "POST", "DELETE"}) {
    const std::optional<Response> refused =
        cross_site_problem(request(method, {{"host", "attacker.example:8080"}}), false, {});
    EXPECT_EQ(status(refused), 403) << method;
    EXPECT_NE(refused->body.find("host-not-allowed"), std::string::npos);
    EXPECT_NE(refused->body.find("--allow-host"), std::string::npos) << "says what to do";
  }
  EXPECT_FALSE(cross_site_problem(request("GET", {}), false, {})) << "HTTP/1.0 has no Host";
}

TEST(RequestOrigin, ChangesFromAnotherOriginAreRefusedAndFromOurOwnOrNoneTaken) {
  const std::map<std::string, std::string> ours = {{"host", "127.0.0.1:8080"}};
  EXPECT_FALSE(cross_site_problem(request("POST", ours), false, {})) << "curl sends no Origin";
  auto with = [&](std::string name, std::string value) {
    auto headers = ours;
    headers[std::move(name)] = std::move(value);
    return headers;
  };
  EXPECT_FALSE(
      cross_site_problem(request("POST", with("origin", "http://127.0.0.1:8080")), false, {}));
  for (const char* origin :
       {"http://attacker.example", "null", "http://127.0.0.1:9999", "http://localhost:8080"}) {
    EXPECT_EQ(status(cross_site_problem(request("POST", with("origin", origin)), false, {})), 403)
        << origin;
    EXPECT_EQ(status(cross_site_problem(request("DELETE", with("origin", origin)), false, {})), 403)
        << origin;
    EXPECT_FALSE(cross_site_problem(request("GET", with("origin", origin)), false, {}))
        << "reading is not refused: the browser keeps the answer from the page";
    EXPECT_EQ(status(cross_site_problem(request("GET", with("origin", origin)), true, {})), 403)
        << "a page may open a WebSocket to any origin: " << origin;
  }
  EXPECT_EQ(
      status(cross_site_problem(request("POST", with("sec-fetch-site", "cross-site")), false, {})),
      403);
  EXPECT_FALSE(
      cross_site_problem(request("POST", with("sec-fetch-site", "same-origin")), false, {}));
}

TEST(RequestOrigin, AChangeTakesOnlyAJsonBody) {
  auto typed = [](std::string type) {
    return std::map<std::string, std::string>{{"host", "127.0.0.1"}, {"content-type", type}};
  };
  for (const char* type : {"application/x-www-form-urlencoded", "multipart/form-data; boundary=x",
                           "text/plain", "text/plain; charset=utf-8"})
    EXPECT_EQ(status(cross_site_problem(request("POST", typed(type), "a=1"), false, {})), 415)
        << type;
  for (const char* type :
       {"application/json", "Application/JSON; charset=utf-8", "application/merge-patch+json"})
    EXPECT_FALSE(cross_site_problem(request("POST", typed(type), "{}"), false, {})) << type;
  EXPECT_EQ(status(cross_site_problem(request("POST", {{"host", "127.0.0.1"}}, "{}"), false, {})),
            415)
      << "a body without a type";
}

}  // namespace
}  // namespace riser::server
