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

TEST(RequestTarget, EscapesMustDecodeToUtf8AndTheRefusalNamesThePart) {
  std::string why;
  EXPECT_EQ(parse_target("/presets/%C3%A9", &why)->path, "/presets/\xC3\xA9");  // é
  EXPECT_FALSE(parse_target("/runs/%FF/stream", &why));
  EXPECT_EQ(why, "the path does not decode to UTF-8");
  EXPECT_FALSE(parse_target("/a?state=%C0%80", &why));  // an overlong NUL
  EXPECT_EQ(why, "query parameter \"state\" does not decode to UTF-8");
  EXPECT_FALSE(parse_target("/a?%ED%A0%80=1", &why));  // a surrogate
  EXPECT_EQ(why, "a query parameter's name does not decode to UTF-8");
  EXPECT_FALSE(parse_target(std::string_view("/a\0b", 4), &why));  // a raw NUL
  EXPECT_EQ(why, "the path holds a NUL (%00)");
  EXPECT_FALSE(parse_target("/a%zz", &why));
  EXPECT_NE(why.find("malformed percent escape"), std::string::npos) << why;
}

TEST(HttpText, WhitespaceTrimsAndLettersLowerAsHttpComparesThem) {
  EXPECT_EQ(trim_whitespace(" \t chunked \t"), "chunked");
  EXPECT_EQ(trim_whitespace(" \t "), "");
  EXPECT_EQ(trim_whitespace("a b"), "a b");
  EXPECT_EQ(lower_case("Application/JSON; Charset=UTF-8"), "application/json; charset=utf-8");
}

TEST(Utf8, AcceptsEveryWellFormedLengthAndRefusesTheIllFormedOnes) {
  // RFC 3629 section 4: overlong forms, surrogates and code points beyond U+10FFFF are not UTF-8.
  EXPECT_TRUE(is_utf8(""));
  EXPECT_TRUE(is_utf8("ascii"));
  EXPECT_TRUE(is_utf8("\xC2\x80"));           // U+0080
  EXPECT_TRUE(is_utf8("\xE2\x82\xAC"));       // U+20AC
  EXPECT_TRUE(is_utf8("\xF4\x8F\xBF\xBF"));   // U+10FFFF
  EXPECT_FALSE(is_utf8("\x80"));              // a continuation byte alone
  EXPECT_FALSE(is_utf8("\xC3"));              // truncated
  EXPECT_FALSE(is_utf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(is_utf8("\xE0\x80\xAF"));      // overlong '/'
  EXPECT_FALSE(is_utf8("\xED\xA0\x80"));      // U+D800
  EXPECT_FALSE(is_utf8("\xF4\x90\x80\x80"));  // U+110000
  EXPECT_FALSE(is_utf8("\xFF"));
}

TEST(RequestTarget, AMediaTypeIsReadWithoutItsParametersInLowerCase) {
  EXPECT_EQ(media_type("Application/JSON; charset=utf-8"), "application/json");
  EXPECT_EQ(media_type(" text/plain "), "text/plain");
  EXPECT_EQ(media_type("application/merge-patch+json;x=1"), "application/merge-patch+json");
  EXPECT_EQ(media_type(""), "");
}

}  // namespace
}  // namespace riser::server
