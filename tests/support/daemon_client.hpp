#pragma once

// Test support for the daemon: start a real riserd process on a free loopback port and talk to
// it over HTTP and WebSocket with Beast's synchronous client.

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace riser::test {

struct HttpReply {
  int status = 0;
  std::map<std::string, std::string> headers;  // names in lower case
  std::string body;
  std::string header(const std::string& name) const;
};

// A riserd child process; killed (SIGKILL) by the destructor if still running.
class DaemonProcess {
 public:
  // Starts `riserd --listen 127.0.0.1:0 --data DATA ARGS...` and waits for its "listening" line.
  DaemonProcess(const std::filesystem::path& data, const std::vector<std::string>& args = {});
  ~DaemonProcess();
  DaemonProcess(const DaemonProcess&) = delete;
  DaemonProcess& operator=(const DaemonProcess&) = delete;

  unsigned short port() const { return port_; }
  pid_t pid() const { return pid_; }
  // Sends the signal and waits for the exit; returns the exit status (or 128 + signal).
  int stop(int signal);

 private:
  pid_t pid_ = -1;
  unsigned short port_ = 0;
};

// Sends `request` (an HTTP call that may fail as the daemon dies) on a thread of its own and
// kills the daemon with SIGKILL at the `events`-th inotify event of `mask` on `watched`, waiting
// at most a minute for them; true when they came (the kill fell inside the request), false when
// the minute passed (the daemon is killed all the same).
bool kill_at_event(DaemonProcess& daemon, const std::filesystem::path& watched, std::uint32_t mask,
                   int events, const std::function<void()>& request);

// Starts riserd with these arguments and returns its exit code and what it wrote to stderr,
// for configurations it must refuse (it exits before listening).
std::pair<int, std::string> riserd_refusal(const std::vector<std::string>& args);

HttpReply http(unsigned short port, const std::string& method, const std::string& target,
               const std::string& body = "",
               const std::map<std::string, std::string>& headers = {
                   {"Content-Type", "application/json"}});

// Sends raw bytes and returns the raw reply, for requests a client library would not send.
std::string raw_http(unsigned short port, const std::string& bytes);

// POSTs a submission to /api/v1/runs, expects 201 (a test failure otherwise) and returns the run's
// id ("" when there is none).
std::string submit(unsigned short port, const std::string& body);

// Polls GET /api/v1/runs/{id} until its state is `state` or any terminal state; returns the last
// state seen, or "" when the deadline passes.
std::string wait_for_state(unsigned short port, const std::string& id, const std::string& state,
                           std::chrono::seconds deadline = std::chrono::seconds(300));

class StreamClient {
 public:
  struct Message {
    bool binary = false;
    std::string data;
  };

  // `headers` go on the handshake request (an Origin, an Authorization).
  StreamClient(unsigned short port, const std::string& target, int receive_buffer_bytes = 0,
               const std::map<std::string, std::string>& headers = {});
  ~StreamClient();
  void send_text(const std::string& text);
  // The next message, or nothing when the server closed the stream.
  std::optional<Message> read();
  bool open() const;
  // Sends a close frame with `code` and returns the code of the server's close frame; none when
  // the server closed the connection without one.
  std::optional<int> close_with(int code);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The riserd this build made, or the one $RISER_RISERD names (a benchmark's other build).
std::filesystem::path riserd_path();

}  // namespace riser::test
