// The WebSocket stream of riserd (server/stream_session.cpp, docs/design.md section 3.3) with
// Beast's client against a real daemon: the hello describes the run; binary frames at the
// subscribed rate decode and agree with the run (inside the domain, known species, porosity in (0,
// 1], time = step * dt); the stream of a run that ends sends its last frame, equal to the final
// snapshot, and says it ended; a viewer that reads nothing does not hold the run back (it
// finishes, the frames the viewer could not take are counted as dropped, and the viewer is
// closed when it answers no ping within the idle timeout); the limit of viewers per run holds.

#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "sim/output/snapshot.hpp"
#include "sim/run/frame.hpp"
#include "tests/support/daemon_client.hpp"
#include "tests/support/temp_dir.hpp"

namespace riser::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string submit(unsigned short port, double end_s) {
  const Json body{{"preset", "inelastic"}, {"overrides", {{"time", {{"end_s", end_s}}}}}};
  const HttpReply reply = http(port, "POST", "/api/v1/runs", body.dump());
  EXPECT_EQ(reply.status, 201) << reply.body;
  return Json::parse(reply.body)["id"];
}

double metric(unsigned short port, const std::string& name) {
  const std::string text = http(port, "GET", "/metrics").body;
  const std::size_t at = text.find("\n" + name + " ");
  return at == std::string::npos ? -1.0 : std::stod(text.substr(at + name.size() + 2));
}

TEST(Stream, HelloFramesAndTheEnd) {
  const fs::path data = fresh_directory("frames");
  DaemonProcess daemon(data, {"--workers", "1"});
  // 1000 steps: at least a third of a second in a release build, so 30 Hz gives 5 frames or more.
  const std::string id = submit(daemon.port(), 0.05);
  StreamClient client(daemon.port(), "/api/v1/runs/" + id + "/stream");
  const auto hello_message = client.read();
  ASSERT_TRUE(hello_message && !hello_message->binary);
  const Json hello = Json::parse(hello_message->data);
  EXPECT_EQ(hello["type"], "hello");
  EXPECT_EQ(hello["run"], id);
  const double width = hello["domain"]["width_m"], height = hello["domain"]["height_m"];
  EXPECT_EQ(hello["grid"]["nx"], 22);
  EXPECT_EQ(hello["grid"]["ny"], 44);
  const std::size_t species = hello["species"].size();
  EXPECT_EQ(species, 1u);
  EXPECT_EQ(hello["frame_header_bytes"], kFrameHeaderBytes);
  client.send_text(R"({"type":"subscribe","rate_hz":30})");
  client.send_text(R"({"type":"subscribe","rate_hz":1000})");  // out of range: an error

  const double dt = 5e-5;
  std::vector<Frame> frames;
  bool subscribed = false, refused = false, ended = false;
  std::string end_state;
  // The matrices are described in the hello, or in the scalars message when the hello came before
  // the first diagnostic record: a height distribution and two histograms, 44 + 40 + 40 values.
  std::size_t matrix_values = 0;
  const auto describe_matrices = [&matrix_values](const Json& matrices) {
    for (const Json& matrix : matrices)
      matrix_values += matrix["axis"]["values"].size();
  };
  describe_matrices(hello["matrices"]);
  while (auto message = client.read()) {
    if (message->binary) {
      frames.push_back(decode_frame(message->data));
      continue;
    }
    const Json control = Json::parse(message->data);
    if (control["type"] == "scalars") describe_matrices(control["matrices"]);
    if (control["type"] == "subscribed") subscribed = control["rate_hz"] == 30.0;
    if (control["type"] == "error") refused = control["pointer"] == "/rate_hz";
    if (control["type"] == "ended") {
      ended = true;
      end_state = control["state"];
    }
  }
  EXPECT_TRUE(subscribed);
  EXPECT_TRUE(refused);
  ASSERT_TRUE(ended);
  EXPECT_EQ(end_state, "succeeded");
  EXPECT_EQ(matrix_values, 44u + 40u + 40u);
  ASSERT_GE(frames.size(), 5u);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    if (k > 0) {
      EXPECT_GT(f.sequence, frames[k - 1].sequence);
      EXPECT_GE(f.step, frames[k - 1].step);
    }
    EXPECT_NEAR(f.time_s, static_cast<double>(f.step) * dt, 1e-12);
    ASSERT_EQ(f.position.size(), 2 * f.particle_count());
    ASSERT_EQ(f.speed.size(), f.particle_count());
    for (std::size_t i = 0; i < f.particle_count(); ++i) {
      EXPECT_GE(f.position[2 * i], 0.0f);
      EXPECT_LE(f.position[2 * i], static_cast<float>(width));
      EXPECT_LE(f.position[2 * i + 1], static_cast<float>(height) * 1.01f);
      EXPECT_LT(f.species[i], species);
      EXPECT_GE(f.speed[i], 0.0f);
    }
    ASSERT_EQ(f.porosity.size(), 22u * 44u);
    for (const float eps : f.porosity) {
      EXPECT_GT(eps, 0.0f);
      EXPECT_LE(eps, 1.0f);
    }
    EXPECT_EQ(f.gas_velocity.size(), 2u * 22u * 44u);
    EXPECT_FALSE(f.scalars.empty());
    EXPECT_EQ(f.matrices.size(), matrix_values);
  }
  const Frame& last = frames.back();
  EXPECT_EQ(last.step, 1000);
  const output::Snapshot final_snapshot =
      output::read_snapshot(data / "runs" / id / "snapshots" / "snap_000005.h5");
  ASSERT_EQ(final_snapshot.step, 1000);
  ASSERT_EQ(final_snapshot.particles.x.size(), last.particle_count());
  for (std::size_t i = 0; i < last.particle_count(); ++i)
    ASSERT_EQ(last.position[2 * i + 1], static_cast<float>(final_snapshot.particles.y[i]));

  // A finished run's stream: hello, its last frame, ended.
  StreamClient replay(daemon.port(), "/api/v1/runs/" + id + "/stream");
  std::vector<bool> kinds;
  std::optional<Frame> replayed;
  while (auto message = replay.read()) {
    kinds.push_back(message->binary);
    if (message->binary) replayed = decode_frame(message->data);
  }
  EXPECT_EQ(kinds, (std::vector<bool>{false, true, false}));
  ASSERT_TRUE(replayed);
  EXPECT_EQ(replayed->step, 1000);
  EXPECT_GE(metric(daemon.port(), "riser_frames_sent_total"), static_cast<double>(frames.size()));
}

TEST(Stream, AViewerThatReadsNothingDoesNotHoldTheRunBack) {
  DaemonProcess daemon(fresh_directory("slow"), {"--workers", "1", "--viewer-timeout", "5"});
  // A run far longer than the test, which waits for the conditions it asserts however slow the
  // machine: the run stepping before the viewer comes (a viewer that answers no ping is closed
  // after the 5 s timeout), then frames dropped for it, then the run stepping on.
  const std::string id = submit(daemon.port(), 1.0);
  const auto steps = [&] {
    return Json::parse(http(daemon.port(), "GET", "/api/v1/runs/" + id).body)["progress"]["steps"]
        .get<std::int64_t>();
  };
  const auto until = [](auto condition, int seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    while (!condition() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return condition();
  };
  ASSERT_TRUE(until([&] { return steps() > 0; }, 120)) << "the run never started";
  StreamClient stalled(daemon.port(), "/api/v1/runs/" + id + "/stream", 4096);
  stalled.send_text(R"({"type":"subscribe","rate_hz":60})");
  EXPECT_TRUE(until([&] { return metric(daemon.port(), "riser_frames_dropped_total") > 0.0; }, 5))
      << "no frame was dropped for a viewer that reads nothing";
  const std::int64_t steps_then = steps();
  EXPECT_TRUE(until([&] { return steps() > steps_then + 20; }, 60))
      << "the run stopped stepping behind the stalled viewer";
  EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/runs/" + id + "/cancel").status, 202);
  // It answers no ping, so the daemon closes it after the 5 s idle timeout.
  EXPECT_TRUE(until([&] { return metric(daemon.port(), "riser_viewers") == 0.0; }, 20));
  EXPECT_EQ(http(daemon.port(), "GET", "/healthz").status, 200);
}

TEST(Stream, TheViewerLimitHolds) {
  DaemonProcess daemon(fresh_directory("limit"), {"--workers", "1", "--viewers-per-run", "2"});
  const std::string id = submit(daemon.port(), 1.0);
  ASSERT_EQ(wait_for_state(daemon.port(), id, "running"), "running");
  const std::string target = "/api/v1/runs/" + id + "/stream";
  StreamClient first(daemon.port(), target);
  StreamClient second(daemon.port(), target);
  ASSERT_TRUE(first.read());
  ASSERT_TRUE(second.read());
  EXPECT_ANY_THROW(StreamClient third(daemon.port(), target));
  EXPECT_EQ(metric(daemon.port(), "riser_viewers_refused_total"), 1.0);
  EXPECT_EQ(http(daemon.port(), "POST", "/api/v1/runs/" + id + "/cancel").status, 202);
}

}  // namespace
}  // namespace riser::test
