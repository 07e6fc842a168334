#include "tests/support/daemon_client.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

namespace riser::test {

namespace beast = boost::beast;
namespace bhttp = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

pid_t spawn(const std::vector<std::string>& args, int stdout_fd, int stderr_fd) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    if (stdout_fd >= 0) dup2(stdout_fd, 1);
    if (stderr_fd >= 0) dup2(stderr_fd, 2);
    std::vector<char*> argv;
    for (const std::string& arg : args)
      argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

std::string read_all(int fd) {
  std::string text;
  char chunk[4096];
  ssize_t n = 0;
  while ((n = ::read(fd, chunk, sizeof chunk)) > 0)
    text.append(chunk, static_cast<std::size_t>(n));
  return text;
}

int exit_code(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

std::string HttpReply::header(const std::string& name) const {
  const auto found = headers.find(lower(name));
  return found == headers.end() ? "" : found->second;
}

std::filesystem::path riserd_path() {
  if (const char* other = std::getenv("RISER_RISERD"); other != nullptr && *other != '\0')
    return other;
  return RISERD_PATH;
}

DaemonProcess::DaemonProcess(const std::filesystem::path& data,
                             const std::vector<std::string>& args) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  std::vector<std::string> argv = {riserd_path().string(), "--listen", "127.0.0.1:0", "--data",
                                   data.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  pid_ = spawn(argv, pipe_fds[1], -1);
  close(pipe_fds[1]);
  std::string line;
  char c = 0;
  while (::read(pipe_fds[0], &c, 1) == 1 && c != '\n')
    line.push_back(c);
  // The daemon writes once more when it stops; a thread keeps the pipe drained till then.
  std::thread([fd = pipe_fds[0]] {
    read_all(fd);
    close(fd);
  }).detach();
  const std::string marker = "listening on http://";
  const std::size_t at = line.find(marker);
  const std::size_t space = line.find(' ', at + marker.size());
  const std::size_t colon = line.rfind(':', space);
  if (at == std::string::npos || space == std::string::npos || colon == std::string::npos) {
    stop(SIGKILL);
    throw std::runtime_error("riserd did not start: \"" + line + "\"");
  }
  port_ = static_cast<unsigned short>(std::stoi(line.substr(colon + 1)));
}

DaemonProcess::~DaemonProcess() {
  if (pid_ > 0) stop(SIGKILL);
}

int DaemonProcess::stop(int signal) {
  if (pid_ <= 0) return -1;
  kill(pid_, signal);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return exit_code(status);
}

std::pair<int, std::string> riserd_refusal(const std::vector<std::string>& args) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  std::vector<std::string> argv = {riserd_path().string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = spawn(argv, pipe_fds[1], pipe_fds[1]);
  close(pipe_fds[1]);
  const std::string output = read_all(pipe_fds[0]);
  close(pipe_fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return {exit_code(status), output};
}

bool kill_at_event(DaemonProcess& daemon, const std::filesystem::path& watched, std::uint32_t mask,
                   int events, const std::function<void()>& request) {
  const int watch = inotify_init1(IN_CLOEXEC);
  if (watch < 0 || inotify_add_watch(watch, watched.c_str(), mask) < 0)
    throw std::runtime_error("cannot watch " + watched.string());
  std::thread requesting([&] {
    try {
      request();
    } catch (const std::exception&) {
      // The connection ends with the daemon: the client never learns the outcome.
    }
  });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  int seen = 0;
  while (seen < events) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd event{watch, POLLIN, 0};
    if (left.count() <= 0 || poll(&event, 1, static_cast<int>(left.count())) != 1) break;
    // Reading each batch at once keeps the kernel from merging the events that follow.
    alignas(inotify_event) char buffer[4096];
    const ssize_t bytes = read(watch, buffer, sizeof buffer);
    for (ssize_t at = 0; at < bytes; ++seen) {
      inotify_event header{};
      std::memcpy(&header, buffer + at, sizeof header);
      at += static_cast<ssize_t>(sizeof header + header.len);
    }
  }
  daemon.stop(SIGKILL);
  requesting.join();
  close(watch);
  return seen >= events;
}

HttpReply http(unsigned short port, const std::string& method, const std::string& target,
               const std::string& body, const std::map<std::string, std::string>& headers) {
  net::io_context io;
  beast::tcp_stream stream(io);
  stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  bhttp::request<bhttp::string_body> request(bhttp::string_to_verb(method), target, 11);
  request.set(bhttp::field::host, "127.0.0.1");
  for (const auto& [name, value] : headers)
    request.set(name, value);
  request.body() = body;
  request.prepare_payload();
  bhttp::write(stream, request);
  beast::flat_buffer buffer;
  bhttp::response_parser<bhttp::string_body> parser;
  parser.body_limit(1ull << 32);
  bhttp::read(stream, buffer, parser);
  HttpReply reply;
  reply.status = static_cast<int>(parser.get().result_int());
  for (const auto& field : parser.get())
    reply.headers[lower(field.name_string())] = std::string(field.value());
  reply.body = parser.get().body();
  beast::error_code ignored;
  stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
  return reply;
}

std::string raw_http(unsigned short port, const std::string& bytes) {
  net::io_context io;
  tcp::socket socket(io);
  socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  net::write(socket, net::buffer(bytes));
  std::string reply;
  beast::error_code error;
  char chunk[4096];
  while (true) {
    const std::size_t n = socket.read_some(net::buffer(chunk), error);
    reply.append(chunk, n);
    if (error) break;
  }
  return reply;
}

std::string submit(unsigned short port, const std::string& body) {
  const HttpReply reply = http(port, "POST", "/api/v1/runs", body);
  EXPECT_EQ(reply.status, 201) << reply.body;
  const nlohmann::json answer = nlohmann::json::parse(reply.body, nullptr, false);
  return answer.is_object() ? answer.value("id", "") : "";
}

std::string wait_for_state(unsigned short port, const std::string& id, const std::string& state,
                           std::chrono::seconds deadline) {
  const auto until = std::chrono::steady_clock::now() + deadline;
  std::string seen;
  while (std::chrono::steady_clock::now() < until) {
    const HttpReply reply = http(port, "GET", "/api/v1/runs/" + id);
    const std::size_t at = reply.body.find("\"state\": \"");
    if (at != std::string::npos) {
      const std::size_t start = at + 10;
      seen = reply.body.substr(start, reply.body.find('"', start) - start);
      if (seen == state || seen == "succeeded" || seen == "failed" || seen == "cancelled")
        return seen;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return "";
}

struct StreamClient::Impl {
  net::io_context io;
  websocket::stream<tcp::socket> ws{io};
  bool open = false;
};

StreamClient::StreamClient(unsigned short port, const std::string& target, int receive_buffer_bytes,
                           const std::map<std::string, std::string>& headers)
    : impl_(std::make_unique<Impl>()) {
  tcp::socket& socket = impl_->ws.next_layer();
  socket.open(tcp::v4());
  if (receive_buffer_bytes > 0)
    socket.set_option(net::socket_base::receive_buffer_size(receive_buffer_bytes));
  socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  impl_->ws.set_option(websocket::stream_base::decorator([headers](websocket::request_type& r) {
    for (const auto& [name, value] : headers)
      r.set(name, value);
  }));
  impl_->ws.handshake("127.0.0.1", target);
  impl_->open = true;
}

std::optional<int> StreamClient::close_with(int code) {
  beast::error_code error;
  impl_->ws.close(websocket::close_reason(static_cast<std::uint16_t>(code)), error);
  impl_->open = false;
  if (error) return std::nullopt;
  return impl_->ws.reason().code;
}

StreamClient::~StreamClient() {
  beast::error_code ignored;
  impl_->ws.next_layer().close(ignored);
}

void StreamClient::send_text(const std::string& text) {
  impl_->ws.text(true);
  impl_->ws.write(net::buffer(text));
}

std::optional<StreamClient::Message> StreamClient::read() {
  beast::flat_buffer buffer;
  beast::error_code error;
  impl_->ws.read(buffer, error);
  if (error) {
    impl_->open = false;
    return std::nullopt;
  }
  return Message{impl_->ws.got_binary(), beast::buffers_to_string(buffer.data())};
}

bool StreamClient::open() const {
  return impl_->open;
}

}  // namespace riser::test
