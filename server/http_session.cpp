#include "server/http_session.hpp"

#include <boost/asio/dispatch.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <memory>
#include <optional>

#include "server/problem.hpp"
#include "server/request_target.hpp"
#include "server/stream_session.hpp"

namespace riser::server {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

constexpr std::string_view kStreamSuffix = "/stream";
constexpr std::string_view kRunsPrefix = "/api/v1/runs/";

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The run id of a stream path /api/v1/runs/{id}/stream, if it is one.
std::optional<std::string> stream_run(const std::string& path) {
  if (!path.starts_with(kRunsPrefix) || !path.ends_with(kStreamSuffix)) return std::nullopt;
  std::string id =
      path.substr(kRunsPrefix.size(), path.size() - kRunsPrefix.size() - kStreamSuffix.size());
  if (id.empty() || id.find('/') != std::string::npos) return std::nullopt;
  return id;
}

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, SessionContext& context)
      : stream_(std::move(socket)), context_(context) {}

  void start() {
    net::dispatch(stream_.get_executor(),
                  beast::bind_front_handler(&HttpSession::read, shared_from_this()));
  }

 private:
  void read() {
    parser_.emplace();
    parser_->body_limit(context_.body_limit);
    parser_->header_limit(static_cast<std::uint32_t>(context_.header_limit));
    stream_.expires_after(context_.request_timeout);
    http::async_read(stream_, buffer_, *parser_,
                     beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
  }

  void on_read(beast::error_code error, std::size_t) {
    if (error == http::error::end_of_stream || error == beast::error::timeout ||
        error == net::error::operation_aborted || error == net::error::connection_reset) {
      close();
      return;
    }
    if (error == http::error::body_limit) {
      send(problem(
               413, "body-too-large", "Request body too large",
               "request bodies are limited to " + std::to_string(context_.body_limit) + " bytes"),
           false);
      return;
    }
    if (error == http::error::header_limit) {
      send(problem(431, "headers-too-large", "Request headers too large",
                   "request headers are limited to " + std::to_string(context_.header_limit) +
                       " bytes"),
           false);
      return;
    }
    if (error) {
      send(problem(400, "bad-request", "Bad request", "malformed HTTP: " + error.message()), false);
      return;
    }
    http::request<http::string_body> message = parser_->release();
    const std::optional<RequestTarget> target = parse_target(message.target());
    if (!target) {
      send(problem(400, "bad-request", "Bad request",
                   "the request target is not a valid origin-form path"),
           false);
      return;
    }
    if (beast::websocket::is_upgrade(message)) {
      upgrade(std::move(message), *target);
      return;
    }
    Request request;
    request.method = std::string(message.method_string());
    request.path = target->path;
    request.query = target->query;
    for (const auto& field : message)
      request.headers[lower(field.name_string())] = std::string(field.value());
    request.body = std::move(message.body());
    send(context_.api.handle(request), message.keep_alive());
  }

  void upgrade(http::request<http::string_body> message, const RequestTarget& target) {
    const std::optional<std::string> id = stream_run(target.path);
    if (!id) {
      send(problem(404, "not-found", "Not found",
                   "WebSocket streams are at /api/v1/runs/{id}/stream, not " + target.path),
           false);
      return;
    }
    const std::shared_ptr<FrameSlot> slot = context_.runs.frames(*id);
    if (!slot) {
      send(problem(404, "run-not-found", "No such run", "there is no run " + *id), false);
      return;
    }
    const std::optional<std::uint64_t> viewer = slot->attach(10.0);
    if (!viewer) {
      ++context_.metrics.viewers_refused;
      send(problem(503, "too-many-viewers", "Too many viewers",
                   "run " + *id + " has as many viewers as this daemon allows")
               .with_header("Retry-After", "30"),
           false);
      return;
    }
    stream_.expires_never();
    serve_stream(stream_.release_socket(), std::move(message), context_, *id, slot, *viewer);
  }

  void send(const Response& response, bool keep_alive) {
    keep_alive_ = keep_alive;
    const auto status = static_cast<http::status>(response.status);
    if (!response.file.empty()) {
      http::file_body::value_type body;
      beast::error_code error;
      body.open(response.file.c_str(), beast::file_mode::scan, error);
      if (error) {
        send(problem(404, "not-found", "Not found", "the file is gone"), keep_alive);
        return;
      }
      auto message = std::make_shared<http::response<http::file_body>>(
          std::piecewise_construct, std::make_tuple(std::move(body)), std::make_tuple(status, 11));
      decorate(*message, response);
      write(message);
    } else {
      auto message = std::make_shared<http::response<http::string_body>>(status, 11);
      message->body() = response.body;
      decorate(*message, response);
      write(message);
    }
  }

  template <typename Message>
  void decorate(Message& message, const Response& response) {
    message.set(http::field::server, "riserd");
    if (!response.content_type.empty())
      message.set(http::field::content_type, response.content_type);
    message.set(http::field::cache_control, "no-store");
    for (const auto& [name, value] : response.headers)
      message.set(name, value);
    message.keep_alive(keep_alive_);
    message.prepare_payload();
  }

  template <typename Message>
  void write(std::shared_ptr<Message> message) {
    stream_.expires_after(context_.request_timeout);
    http::async_write(stream_, *message,
                      [self = shared_from_this(), message](beast::error_code error, std::size_t) {
                        self->on_write(error);
                      });
  }

  void on_write(beast::error_code error) {
    if (error || !keep_alive_) {
      close();
      return;
    }
    read();
  }

  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  SessionContext& context_;
  std::optional<http::request_parser<http::string_body>> parser_;
  bool keep_alive_ = true;
};

}  // namespace

void serve_http(tcp::socket socket, SessionContext& context) {
  std::make_shared<HttpSession>(std::move(socket), context)->start();
}

}  // namespace riser::server
