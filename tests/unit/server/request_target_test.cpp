// Request targets (server/request_target.cpp): percent-decoding of path and query (RFC 3986),
// '+' as a space in queries only, and refusal of malformed escapes, escaped NULs and targets
// that are not in origin form.

#include "server/request_target.hpp"

#include <gtest/gtest.h>

namespace riser::server {
namespace {

TEST(RequestTarget, PathAndQueryAreDecoded) {
  const auto target = parse_target("/api/v1/runs%2Frun-1?state=running%2Cqueued&limit=5&x=a+b&&");
  ASSERT_TRUE(target);
  EXPECT_EQ(target->path, "/api/v1/runs/run-1");
  EXPECT_EQ(target->query.at("state"), "running,queued");
  EXPECT_EQ(target->query.at("limit"), "5");
  EXPECT_EQ(target->query.at("x"), "a b");
  EXPECT_EQ(target->query.size(), 3u);
}

TEST(RequestTarget, PlusInAPathStaysAPlus) {
  EXPECT_EQ(parse_target("/a+b")->path, "/a+b");
}

TEST(RequestTarget, EncodedDotsDecodeSoThatTheFileCheckSeesThem) {
  EXPECT_EQ(parse_target("/%2e%2e/etc/passwd")->path, "/../etc/passwd");
}

TEST(RequestTarget, MalformedTargetsAreRefused) {
  EXPECT_FALSE(parse_target("api/v1/runs"));
  EXPECT_FALSE(parse_target("http://example.org/"));
  EXPECT_FALSE(parse_target("/a%2"));
  EXPECT_FALSE(parse_target("/a%zz"));
  EXPECT_FALSE(parse_target("/a%00b"));
  EXPECT_FALSE(parse_target("/a?x=%0"));
}

}  // namespace
}  // namespace riser::server
