#include "server/http_session.hpp"

#include <algorithm>
#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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

// The run id of a stream path /api/v1/runs/{id}/stream, if it is one.
std::optional<std::string> stream_run(const std::string& path) {
  if (!path.starts_with(kRunsPrefix) || !path.ends_with(kStreamSuffix)) return std::nullopt;
  std::string id =
      path.substr(kRunsPrefix.size(), path.size() - kRunsPrefix.size() - kStreamSuffix.size());
  if (id.empty() || id.find('/') != std::string::npos) return std::nullopt;
  return id;
}

// RFC 6455 section 4.1: the key is a nonce of 16 bytes in base64, so 24 characters, the last
// two "=" and the 22nd one that leaves the 4 unused bits zero.
bool is_websocket_key(std::string_view key) {
  constexpr std::string_view alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  if (key.size() != 24 || !key.ends_with("==")) return false;
  for (std::size_t k = 0; k < 22; ++k)
    if (alphabet.find(key[k]) == std::string_view::npos) return false;
  return alphabet.find(key[21]) % 16 == 0;
}

// What RFC 9112 section 6.3 says of a request's Transfer-Encoding: nothing to say when there is
// none or it is exactly "chunked"; a 501 when chunked is last after other codings this server
// does not decode; a 400 otherwise (chunked not last, or an unknown coding alone), since the
// length of the body cannot then be known and the connection must close.
std::optional<Response> transfer_encoding_problem(std::string_view value) {
  std::vector<std::string> codings;
  for (const std::string& part : split_list(value, ','))
    codings.push_back(lower_case(trim_whitespace(part)));
  if (codings.size() == 1 && codings[0] == "chunked") return std::nullopt;
  if (codings.size() > 1 && codings.back() == "chunked" &&
      std::find(codings.begin(), codings.end() - 1, "chunked") == codings.end() - 1) {
    return problem(
        501, "unsupported-transfer-coding", "Transfer coding not implemented",
        "riserd decodes only the chunked transfer coding, not \"" + std::string(value) + "\"",
        {{FieldProblem::Where::header, "transfer-encoding", "expected chunked"}});
  }
  return problem(400, "bad-transfer-encoding", "Bad Transfer-Encoding",
                 "a request's Transfer-Encoding must end in chunked (RFC 9112 section 6.3); "
                 "got \"" +
                     std::string(value) + "\"",
                 {{FieldProblem::Where::header, "transfer-encoding", "expected chunked"}});
}

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, SessionContext& context)
      : stream_(std::move(socket)), context_(context), count_(context.metrics) {}
  ~HttpSession() { context_.idle.remove(idle_id_); }

  void start() {
    net::dispatch(stream_.get_executor(),
                  beast::bind_front_handler(&HttpSession::read, shared_from_this()));
  }

 private:
  // Until the request is whole, the connection waits on its client, and may be closed to make
  // room for another.
  void wait_on_client() {
    idle_id_ = context_.idle.add([weak = weak_from_this()] {
      if (const std::shared_ptr<HttpSession> self = weak.lock())
        net::post(self->stream_.get_executor(), [self] { self->stream_.socket().close(); });
    });
  }

  void read() {
    wait_on_client();
    parser_.emplace();
    parser_->body_limit(context_.body_limit);
    parser_->header_limit(static_cast<std::uint32_t>(context_.header_limit));
    stream_.expires_after(context_.request_timeout);
    http::async_read_header(stream_, buffer_, *parser_,
                            beast::bind_front_handler(&HttpSession::on_header, shared_from_this()));
  }

  // The body is read only once the headers say how long it is.
  void on_header(beast::error_code error, std::size_t) {
    context_.idle.remove(idle_id_);
    if (error) return on_read(error, 0);
    const auto& header = parser_->get();
    if (const auto coding = header.find(http::field::transfer_encoding); coding != header.end()) {
      if (std::optional<Response> refused = transfer_encoding_problem(coding->value()))
        return send(*refused, false);
    }
    if (parser_->is_done()) return on_read({}, 0);
    // A body sent a byte at a time holds the connection as slow headers do (slowloris).
    wait_on_client();
    http::async_read(stream_, buffer_, *parser_,
                     beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
  }

  void on_read(beast::error_code error, std::size_t) {
    context_.idle.remove(idle_id_);
    try {
      handle_read(error);
    } catch (const std::exception& failure) {
      // The API catches its own; this is the session's last line, so that no request can end
      // the process.
      send(context_.api.internal_error(failure.what()), false);
    }
  }

  void handle_read(beast::error_code error) {
    if (error == http::error::end_of_stream || error == beast::error::timeout ||
        error == net::error::operation_aborted || error == net::error::connection_reset ||
        error == net::error::bad_descriptor) {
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
    std::string why;
    const std::optional<RequestTarget> target = parse_target(message.target(), &why);
    if (!target) {
      send(problem(400, "bad-request-target", "Bad request target", why), false);
      return;
    }
    Request request;
    request.method = std::string(message.method_string());
    request.path = target->path;
    request.query = target->query;
    for (const auto& field : message)
      request.headers[lower_case(field.name_string())] = std::string(field.value());
    if (beast::websocket::is_upgrade(message)) {
      if (std::optional<Response> refused = context_.api.refuse_cross_site(request, true))
        return send(*refused, false);
      upgrade(std::move(message), *target, context_.api.bears_token(request));
      return;
    }
    request.body = std::move(message.body());
    net::post(context_.handler_threads, [self = shared_from_this(), request = std::move(request),
                                         keep_alive = message.keep_alive()] {
      Response response = self->context_.api.handle(request);
      net::post(self->stream_.get_executor(), [self, response = std::move(response), keep_alive] {
        self->send(response, keep_alive);
      });
    });
  }

  void upgrade(http::request<http::string_body> message, const RequestTarget& target,
               bool token_holder) {
    // Beast answers a handshake it refuses with plain text; these are refused here first, as
    // problem documents.
    const auto key = message.find(http::field::sec_websocket_key);
    const auto version = message.find(http::field::sec_websocket_version);
    if (message.method() != http::verb::get) {
      send(
          problem(405, "method-not-allowed", "Method not allowed", "a WebSocket handshake is a GET")
              .with_header("Allow", "GET"),
          false);
      return;
    }
    if (key == message.end() || !is_websocket_key(key->value())) {
      send(problem(400, "bad-websocket-handshake", "Bad WebSocket handshake",
                   "a WebSocket handshake needs a Sec-WebSocket-Key (RFC 6455 section 4.1)",
                   {{FieldProblem::Where::header, "sec-websocket-key",
                     "expected 16 bytes in base64: 22 characters of A-Z, a-z, 0-9, + and /, "
                     "then \"==\""}}),
           false);
      return;
    }
    if (version == message.end() || version->value() != "13") {
      send(problem(426, "upgrade-required", "WebSocket version 13 required",
                   "riserd speaks WebSocket version 13 (RFC 6455)",
                   {{FieldProblem::Where::header, "sec-websocket-version", "expected 13"}})
               .with_header("Sec-WebSocket-Version", "13")
               .with_header("Upgrade", "websocket"),
           false);
      return;
    }
    const std::optional<std::string> id = stream_run(target.path);
    if (!id) {
      send(problem(404, "not-found", "Not found",
                   "WebSocket streams are at /api/v1/runs/{id}/stream, not " + target.path),
           false);
      return;
    }
    // The run and its frames are found on the handler threads: the run manager's lock, and for
    // a run that has ended the read of its last snapshot, never hold up an I/O thread.
    auto request = std::make_shared<http::request<http::string_body>>(std::move(message));
    net::post(context_.handler_threads, [self = shared_from_this(), request, id = *id,
                                         token_holder] {
      std::shared_ptr<FrameSlot> slot = self->context_.runs.frames(id);
      std::optional<RunRecord> run = slot ? self->context_.runs.status(id) : std::nullopt;
      net::post(self->stream_.get_executor(), [self, request, id, slot = std::move(slot),
                                               run = std::move(run), token_holder]() mutable {
        self->open_stream(std::move(*request), id, std::move(slot), std::move(run), token_holder);
      });
    });
  }

  void open_stream(http::request<http::string_body> message, const std::string& id,
                   std::shared_ptr<FrameSlot> slot, std::optional<RunRecord> run,
                   bool token_holder) {
    if (!slot) {
      send(problem(404, "run-not-found", "No such run", "there is no run " + id), false);
      return;
    }
    const std::optional<std::uint64_t> viewer = slot->attach(10.0, token_holder);
    if (!viewer) {
      ++context_.metrics.viewers_refused;
      send(problem(503, "too-many-viewers", "Too many viewers",
                   "run " + id + " has as many viewers as this daemon allows" +
                       (token_holder ? " bearing its token"
                                     : "; a viewer bearing the daemon's token has slots of its "
                                       "own"))
               .with_header("Retry-After", "30"),
           false);
      return;
    }
    stream_.expires_never();
    serve_stream(stream_.release_socket(), std::move(message), context_, id, slot, *viewer,
                 std::move(run));
  }

  void send(const Response& response, bool keep_alive) {
    if (!response.file.empty()) {
      send_file(response, keep_alive);
      return;
    }
    keep_alive_ = keep_alive;
    auto message = std::make_shared<http::response<http::string_body>>(
        static_cast<http::status>(response.status), 11);
    message->body() = response.body;
    decorate(*message, response);
    message->prepare_payload();
    write(message);
  }

  // A file goes out in chunks, each read on the handler threads, so that a slow disk never holds
  // an I/O thread; the socket's writes stay on the session's strand.
  struct FileReply {
    http::response<http::buffer_body> message;
    std::optional<http::response_serializer<http::buffer_body>> serializer;
    beast::file file;
    std::uint64_t left = 0;  // bytes not yet read
    std::vector<char> chunk = std::vector<char>(kFileChunkBytes);
    std::size_t filled = 0;
    bool failed = false;  // the file could not be read to its end
  };
  static constexpr std::size_t kFileChunkBytes = 64 * 1024;

  static void read_chunk(FileReply& reply) {
    beast::error_code error;
    const auto wanted = static_cast<std::size_t>(
        std::min<std::uint64_t>(reply.left, static_cast<std::uint64_t>(reply.chunk.size())));
    reply.filled = wanted == 0 ? 0 : reply.file.read(reply.chunk.data(), wanted, error);
    if (error || (wanted > 0 && reply.filled == 0)) reply.failed = true;
    reply.left -= reply.filled;
  }

  void send_file(const Response& response, bool keep_alive) {
    auto reply = std::make_shared<FileReply>();
    net::post(context_.handler_threads, [self = shared_from_this(), reply, response, keep_alive] {
      beast::error_code error;
      reply->file.open(response.file.c_str(), beast::file_mode::scan, error);
      const std::uint64_t size = error ? 0 : reply->file.size(error);
      const bool opened = !error;
      if (opened) {
        reply->left = size;
        read_chunk(*reply);
      }
      net::post(self->stream_.get_executor(), [self, reply, response, keep_alive, opened, size] {
        if (!opened) {
          self->send(problem(404, "not-found", "Not found", "the file is gone"), keep_alive);
          return;
        }
        self->keep_alive_ = keep_alive;
        reply->message.result(static_cast<http::status>(response.status));
        reply->message.version(11);
        self->decorate(reply->message, response);
        reply->message.content_length(size);
        reply->serializer.emplace(reply->message);
        self->write_chunk(reply);
      });
    });
  }

  void write_chunk(const std::shared_ptr<FileReply>& reply) {
    if (reply->failed) {  // shorter than its header said: the connection cannot go on
      close();
      return;
    }
    http::buffer_body::value_type& body = reply->message.body();
    body.data = reply->filled == 0 ? nullptr : reply->chunk.data();
    body.size = reply->filled;
    body.more = reply->left > 0;
    stream_.expires_after(context_.request_timeout);
    http::async_write(stream_, *reply->serializer,
                      [self = shared_from_this(), reply](beast::error_code error, std::size_t) {
                        if (error != http::error::need_buffer) {
                          self->on_write(error);
                          return;
                        }
                        net::post(self->context_.handler_threads, [self, reply] {
                          read_chunk(*reply);
                          net::post(self->stream_.get_executor(),
                                    [self, reply] { self->write_chunk(reply); });
                        });
                      });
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
  IdleConnections::Id idle_id_ = 0;  // while waiting for a request's header or body
  ConnectionCount count_;
};

}  // namespace

void serve_http(tcp::socket socket, SessionContext& context) {
  std::make_shared<HttpSession>(std::move(socket), context)->start();
}

}  // namespace riser::server
