// A viewer's subscription messages (server/subscription.cpp): members change what they name and
// keep the rest; every message that is not a subscription, of whatever shape, is an error at
// the member's pointer, never an exception.

#include "server/subscription.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace riser::server {
namespace {

TEST(Subscription, MembersChangeWhatTheyNameAndKeepTheRest) {
  const Subscription start;
  const auto rate = read_subscription(R"({"type": "subscribe", "rate_hz": 2.5})", start);
  ASSERT_TRUE(std::holds_alternative<Subscription>(rate));
  EXPECT_EQ(std::get<Subscription>(rate).rate_hz, 2.5);
  EXPECT_EQ(std::get<Subscription>(rate).request.sections, start.request.sections);
  const auto sections = read_subscription(
      R"({"type": "subscribe", "sections": ["position", "matrices"], "quantise": true})",
      std::get<Subscription>(rate));
  ASSERT_TRUE(std::holds_alternative<Subscription>(sections));
  const Subscription& s = std::get<Subscription>(sections);
  EXPECT_EQ(s.rate_hz, 2.5);
  EXPECT_EQ(s.request.sections,
            (std::vector<FrameSection>{FrameSection::position, FrameSection::matrices}));
  EXPECT_TRUE(s.request.quantise_fields);
}

TEST(Subscription, AnyOtherShapeIsAnErrorAtItsPointer) {
  // The first seven once ended riserd (type_error.302 from message.value("type", "")).
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"type": 1})", "/type"},
      {R"({"type": null})", "/type"},
      {R"({"type": true})", "/type"},
      {R"({"type": []})", "/type"},
      {R"({"type": {}})", "/type"},
      {"[]", "/type"},
      {"not json", "/type"},
      {R"({"type": "hello"})", "/type"},
      {R"({"type": "subscribe", "rate_hz": "fast"})", "/rate_hz"},
      {R"({"type": "subscribe", "rate_hz": 61})", "/rate_hz"},
      {R"({"type": "subscribe", "rate_hz": 0.05})", "/rate_hz"},
      {R"({"type": "subscribe", "sections": "position"})", "/sections"},
      {R"({"type": "subscribe", "sections": ["position", 3]})", "/sections/1"},
      {R"({"type": "subscribe", "sections": ["velocity"]})", "/sections/0"},
      {R"({"type": "subscribe", "quantise": 1})", "/quantise"},
  };
  for (const auto& [text, pointer] : cases) {
    const auto read = read_subscription(text, Subscription{});
    ASSERT_TRUE(std::holds_alternative<SubscriptionError>(read)) << text;
    EXPECT_EQ(std::get<SubscriptionError>(read).pointer, pointer) << text;
    EXPECT_FALSE(std::get<SubscriptionError>(read).detail.empty()) << text;
  }
  const auto unknown = read_subscription(R"({"type": "subscribe", "sections": ["velocity"]})", {});
  EXPECT_NE(std::get<SubscriptionError>(unknown).detail.find("matrices"), std::string::npos);
}

}  // namespace
}  // namespace riser::server
