// The stream's protocol (server/stream_protocol.cpp). A viewer's subscription messages: members
// change what they name and keep the rest; every message that is not a subscription, of whatever
// shape, is an error at the member's pointer, never an exception. riserd's messages: the hello
// describes the run and every frame section as sim/run/frame.hpp lays it out; the other
// messages say what docs/api.md says they say.

#include "server/stream_protocol.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "sim/case/case_json.hpp"
#include "tests/support/scene.hpp"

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
  EXPECT_TRUE(s.request.quantise);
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

using Json = nlohmann::json;

RunRecord riser_record() {
  RunRecord run;
  run.id = "run-000042";
  run.state = RunState::running;
  run.case_json = write_case_json(test::preset_case("inelastic"));
  run.latest = {{"particles_in_riser", "1", 748.0}, {"solids_holdup", "1", 0.01}};
  run.matrices = std::make_shared<const std::vector<SeriesMatrixInfo>>(
      std::vector<SeriesMatrixInfo>{{"holdup_profile", "1", "height", "m", {0.25, 0.75}}});
  return run;
}

TEST(StreamProtocol, TheHelloDescribesTheRunAndEveryFrameSection) {
  const Json hello = Json::parse(hello_message(riser_record()));
  EXPECT_EQ(hello["type"], "hello");
  EXPECT_EQ(hello["run"], "run-000042");
  EXPECT_EQ(hello["state"], "running");
  const Json spec = Json::parse(riser_record().case_json);
  EXPECT_EQ(hello["domain"], spec["domain"]);
  EXPECT_EQ(hello["grid"], spec["gas"]["grid"]);
  EXPECT_EQ(hello["species"], spec["species"]);
  EXPECT_EQ(hello["frame_header_bytes"], kFrameHeaderBytes);
  EXPECT_EQ(hello["section_entry_bytes"], kFrameSectionEntryBytes);
  EXPECT_EQ(hello["rate_hz"], kDefaultRateHz);
  EXPECT_EQ(hello["limits"]["rate_hz"], (Json{kMinRateHz, kMaxRateHz}));
  ASSERT_EQ(hello["sections"].size(), kFrameSections.size());
  std::set<std::uint32_t> ids;
  for (std::size_t k = 0; k < kFrameSections.size(); ++k) {
    const Json& entry = hello["sections"][k];
    EXPECT_EQ(entry["id"], static_cast<std::uint32_t>(kFrameSections[k]));
    EXPECT_EQ(entry["name"], section_name(kFrameSections[k]));
    EXPECT_TRUE(entry["element"].is_string());
    EXPECT_GE(entry["components"].get<int>(), 1);
    ids.insert(entry["id"].get<std::uint32_t>());
  }
  EXPECT_EQ(ids.size(), kFrameSections.size()) << "section ids are unique";
  EXPECT_EQ(hello["scalars"][0], (Json{{"name", "particles_in_riser"}, {"unit", "1"}}));
  EXPECT_EQ(hello["matrices"][0]["axis"]["values"], (Json{0.25, 0.75}));
}

TEST(StreamProtocol, AHelloOfACaseWithoutGasHasNoGrid) {
  RunRecord run = riser_record();
  run.case_json = write_case_json(test::preset_case("granular_gas_cooling"));
  const Json hello = Json::parse(hello_message(run));
  EXPECT_TRUE(hello["grid"].is_null());
  EXPECT_EQ(hello["sections"].size(), kFrameSections.size());
}

TEST(StreamProtocol, TheRepliesSayWhatTheyAnswer) {
  Subscription subscription;
  subscription.rate_hz = 2.0;
  subscription.request.sections = {FrameSection::position, FrameSection::pressure};
  subscription.request.quantise = true;
  EXPECT_EQ(Json::parse(subscribed_message(subscription)),
            (Json{{"type", "subscribed"},
                  {"rate_hz", 2.0},
                  {"sections", {"position", "pressure"}},
                  {"quantise", true}}));
  EXPECT_EQ(Json::parse(error_message({"/rate_hz", "expected a number"})),
            (Json{{"type", "error"}, {"pointer", "/rate_hz"}, {"detail", "expected a number"}}));
  const Json scalars = Json::parse(scalars_message(riser_record()));
  EXPECT_EQ(scalars["type"], "scalars");
  EXPECT_EQ(scalars["scalars"].size(), 2u);
  EXPECT_EQ(scalars["matrices"][0]["name"], "holdup_profile");
  const Json status = Json::parse(status_message(riser_record()));
  EXPECT_EQ(status["type"], "status");
  EXPECT_EQ(status["run"]["id"], "run-000042");
  EXPECT_EQ(status["run"]["state"], "running");
}

TEST(StreamProtocol, TheLastMessageGivesTheFinalStateAndItsReason) {
  RunRecord failed = riser_record();
  failed.state = RunState::failed;
  failed.reason = "the gas solver diverged at step 12";
  EXPECT_EQ(Json::parse(ended_message(failed)),
            (Json{{"type", "ended"}, {"state", "failed"}, {"reason", failed.reason}}));
  RunRecord succeeded = riser_record();
  succeeded.state = RunState::succeeded;
  EXPECT_TRUE(Json::parse(ended_message(succeeded))["reason"].is_null());
  EXPECT_EQ(Json::parse(ended_message(std::nullopt))["state"], "deleted");
}

}  // namespace
}  // namespace riser::server
