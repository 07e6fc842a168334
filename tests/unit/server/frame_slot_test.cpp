// The latest-frame slot (server/frame_slot.cpp): no frame is due without viewers, the fastest
// viewer sets the rate, publication replaces the frame (only the latest is kept), an encoding is
// shared by viewers with the same request, and the viewer limit holds.

#include "server/frame_slot.hpp"

#include <gtest/gtest.h>

namespace riser::server {
namespace {

Frame frame_at(std::int64_t step) {
  Frame frame;
  frame.step = step;
  frame.position = {0.1f, 0.2f};
  frame.species = {0};
  frame.speed = {1.0f};
  return frame;
}

TEST(FrameSlot, DueOnlyWithViewersAtTheFastestRate) {
  FrameSlot slot(4);
  const auto t0 = FrameSlot::Clock::now();
  EXPECT_FALSE(slot.due(t0));
  const auto slow = slot.attach(1.0);
  ASSERT_TRUE(slow);
  EXPECT_TRUE(slot.due(t0));
  slot.publish(frame_at(1));
  const auto now = FrameSlot::Clock::now();
  EXPECT_FALSE(slot.due(now + std::chrono::milliseconds(500)));
  EXPECT_TRUE(slot.due(now + std::chrono::milliseconds(1001)));
  const auto fast = slot.attach(20.0);
  EXPECT_TRUE(slot.due(now + std::chrono::milliseconds(51)));
  slot.detach(*fast);
  slot.detach(*slow);
  EXPECT_FALSE(slot.due(now + std::chrono::seconds(10)));
}

TEST(FrameSlot, OnlyTheLatestFrameIsKeptAndEncodedOncePerRequest) {
  FrameSlot slot(4);
  EXPECT_EQ(slot.encoded({}), nullptr);
  slot.publish(frame_at(10));
  slot.publish(frame_at(20));
  EXPECT_EQ(slot.latest_sequence(), 2u);
  EXPECT_EQ(slot.latest()->step, 20);
  const auto a = slot.encoded({});
  const auto b = slot.encoded({});
  EXPECT_EQ(a, b);
  EXPECT_EQ(slot.encodings(), 1u);
  FrameRequest positions_only;
  positions_only.sections = {FrameSection::position};
  EXPECT_NE(slot.encoded(positions_only), a);
  EXPECT_EQ(slot.encodings(), 2u);
  EXPECT_EQ(decode_frame(*a).step, 20);
  EXPECT_EQ(decode_frame(*a).sequence, 2u);
  slot.publish(frame_at(30));
  EXPECT_EQ(decode_frame(*slot.encoded({})).step, 30);
}

TEST(FrameSlot, TheViewerLimitHolds) {
  FrameSlot slot(2);
  const auto first = slot.attach(10.0);
  ASSERT_TRUE(first);
  ASSERT_TRUE(slot.attach(10.0));
  EXPECT_FALSE(slot.attach(10.0));
  EXPECT_EQ(slot.viewers(), 2);
  slot.detach(*first);
  EXPECT_TRUE(slot.attach(10.0));
}

TEST(FrameSlot, TokenHoldersHaveSlotsOfTheirOwn) {
  FrameSlot slot(2);
  ASSERT_TRUE(slot.attach(10.0));
  ASSERT_TRUE(slot.attach(10.0));
  EXPECT_FALSE(slot.attach(10.0)) << "the anonymous slots are full";
  std::vector<std::uint64_t> holders;
  for (int k = 0; k < FrameSlot::kTokenHolderSlots; ++k) {
    const std::optional<std::uint64_t> viewer = slot.attach(10.0, true);
    ASSERT_TRUE(viewer) << k;
    holders.push_back(*viewer);
  }
  EXPECT_FALSE(slot.attach(10.0, true)) << "nor are the token holders' without bound";
  EXPECT_FALSE(slot.attach(10.0)) << "and they take no anonymous slot";
  slot.detach(holders.front());
  EXPECT_TRUE(slot.attach(10.0, true));
  EXPECT_EQ(slot.viewers(), 2 + FrameSlot::kTokenHolderSlots);
}

TEST(FrameSlot, TheStatusViewersReadIsTheLastPublishedWithTheSeriesOnceNamed) {
  FrameSlot slot(1);
  EXPECT_FALSE(slot.status());
  RunRecord run;
  run.id = "run-000001";
  run.case_json = std::string(4000, 'c');
  slot.publish_status(run);
  ASSERT_TRUE(slot.status());
  EXPECT_TRUE(slot.status()->case_json.empty()) << "no case copied at every poll";
  EXPECT_TRUE(slot.status()->latest.empty());
  slot.publish_series({{"holdup", "kg", 1.5}}, nullptr);
  run.state = RunState::running;
  slot.publish_status(run);
  const std::shared_ptr<const RunRecord> seen = slot.status();
  EXPECT_EQ(seen->state, RunState::running);
  ASSERT_EQ(seen->latest.size(), 1u) << "a change of state keeps the series";
  EXPECT_EQ(seen->latest[0].name, "holdup");
  slot.publish_removed();
  EXPECT_FALSE(slot.status()) << "a deleted run";
  EXPECT_EQ(seen->state, RunState::running) << "a viewer's copy stays whole";
}

}  // namespace
}  // namespace riser::server
