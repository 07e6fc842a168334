#include "server/stream_session.hpp"

#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <cstring>
#include <deque>

#include "server/stream_protocol.hpp"

namespace riser::server {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

constexpr double kStatusPollS = 0.25;
// The kernel's send buffer of a viewer's socket, fixed rather than autotuned (which grows to
// megabytes): it bounds the memory one viewer can hold, and a viewer that falls behind then
// gets fresh frames instead of seconds of stale ones queued in the kernel.
constexpr int kViewerSendBufferBytes = 512 * 1024;
// The largest message a viewer may send: a subscription naming every section is about 200 bytes.
constexpr std::size_t kMaxViewerMessageBytes = 4096;
// Control messages waiting to be written to one viewer at most. Each message a viewer sends
// queues one reply; a viewer that sends faster than it reads its replies is closed (1008)
// instead of growing the queue.
constexpr std::size_t kMaxQueuedControl = 64;
// The largest close code RFC 6455 section 7.4.2 gives a meaning (4000-4999: private use).
constexpr std::uint16_t kLargestCloseCode = 4999;

std::uint64_t sequence_of(const std::string& bytes) {
  std::uint64_t sequence = 0;
  std::memcpy(&sequence, bytes.data() + 8, sizeof sequence);
  return sequence;
}

class StreamSession : public std::enable_shared_from_this<StreamSession> {
 public:
  StreamSession(tcp::socket socket, http::request<http::string_body> upgrade,
                SessionContext& context, std::string id, std::shared_ptr<FrameSlot> slot,
                std::uint64_t viewer, std::optional<RunRecord> run)
      : run_(std::move(run)),
        ws_(std::move(socket)),
        timer_(ws_.get_executor()),
        upgrade_(std::move(upgrade)),
        context_(context),
        id_(std::move(id)),
        slot_(std::move(slot)),
        viewer_(viewer),
        count_(context.metrics) {}

  ~StreamSession() { detach(); }

  void start() {
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().set_option(
        net::socket_base::send_buffer_size(kViewerSendBufferBytes), ignored);
    websocket::stream_base::timeout timeout{};
    timeout.handshake_timeout = std::chrono::seconds(30);
    timeout.idle_timeout = context_.viewer_timeout;
    timeout.keep_alive_pings = true;
    ws_.set_option(timeout);
    ws_.read_message_max(kMaxViewerMessageBytes);
    // Beast echoes any close code above 999 it does not know to be reserved; RFC 6455 section
    // 7.4 defines none above 4999, so such a close fails the connection instead of being echoed.
    ws_.control_callback([this](websocket::frame_type kind, beast::string_view) {
      if (kind == websocket::frame_type::close && ws_.reason().code > kLargestCloseCode) {
        beast::error_code shut;
        beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, shut);
      }
    });
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& response) { response.set(http::field::server, "riserd"); }));
    ws_.async_accept(upgrade_,
                     beast::bind_front_handler(&StreamSession::on_accept, shared_from_this()));
  }

 private:
  void on_accept(beast::error_code error) {
    if (error) return detach();
    ++context_.metrics.viewers;
    counted_ = true;
    if (!run_) {
      control_.push_back(ended_message(std::nullopt));
      ended_ = true;
    } else {
      state_ = run_->state;
      scalars_sent_ = !run_->latest.empty();
      control_.push_back(hello_message(*run_));
      run_.reset();
    }
    read();
    poll();
    tick();
  }

  void read() {
    ws_.async_read(buffer_, beast::bind_front_handler(&StreamSession::on_read, shared_from_this()));
  }

  void on_read(beast::error_code error, std::size_t) {
    if (error) return detach();
    const std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    try {
      subscribe(text);
    } catch (const std::exception& failure) {
      context_.api.internal_error(std::string("stream subscription: ") + failure.what());
      return end_with(websocket::close_code::internal_error);
    }
    if (control_.size() > kMaxQueuedControl) {
      ++context_.metrics.viewers_closed_for_flooding;
      return end_with(websocket::close_code::policy_error);
    }
    read();
  }

  void subscribe(const std::string& text) {
    const auto read = read_subscription(text, {rate_hz_, request_});
    if (const auto* error = std::get_if<SubscriptionError>(&read)) {
      control_.push_back(error_message(*error));
      return pump();
    }
    const Subscription& subscription = std::get<Subscription>(read);
    rate_hz_ = subscription.rate_hz;
    request_ = subscription.request;
    slot_->set_rate(viewer_, rate_hz_);
    control_.push_back(subscribed_message(subscription));
    sent_sequence_ = 0;  // the new request deserves the current frame at once
    pump();
  }

  void tick() {
    const double interval = std::min(1.0 / rate_hz_, kStatusPollS);
    timer_.expires_after(std::chrono::microseconds(static_cast<std::int64_t>(interval * 1e6)));
    timer_.async_wait([self = shared_from_this()](beast::error_code error) {
      if (error || self->detached_) return;
      self->poll();
      self->tick();
    });
  }

  bool frame_wanted() const {
    if (slot_->latest_sequence() <= sent_sequence_) return false;
    const auto interval = std::chrono::duration<double>(1.0 / rate_hz_);
    return sent_sequence_ == 0 || FrameSlot::Clock::now() - last_frame_sent_ >= interval * 0.9;
  }

  void poll() {
    if (ended_) return pump();
    const std::shared_ptr<const RunRecord> status = slot_->status();
    if (!status) {
      control_.push_back(ended_message(std::nullopt));
      ended_ = true;
      return pump();
    }
    if (status->state != state_) {
      state_ = status->state;
      control_.push_back(status_message(*status));
    }
    if (!scalars_sent_ && !status->latest.empty()) {
      scalars_sent_ = true;
      control_.push_back(scalars_message(*status));
    }
    const std::uint64_t latest = slot_->latest_sequence();
    if (writing_ && latest > sent_sequence_ && latest != dropped_sequence_ &&
        latest != in_flight_sequence_) {
      dropped_sequence_ = latest;
      ++context_.metrics.frames_dropped;
    }
    if (is_terminal(status->state) && !writing_ && latest <= sent_sequence_) {
      control_.push_back(ended_message(*status));
      ended_ = true;
    }
    pump();
  }

  void pump() {
    if (writing_ || detached_) return;
    if (!control_.empty()) {
      writing_ = true;
      writing_control_ = true;
      ws_.text(true);
      ws_.async_write(net::buffer(control_.front()),
                      [self = shared_from_this()](beast::error_code error, std::size_t) {
                        self->writing_ = false;
                        self->writing_control_ = false;
                        if (error) return self->detach();
                        self->control_.pop_front();
                        ++self->context_.metrics.control_messages_sent;
                        self->pump();
                      });
      return;
    }
    if (ended_) return close();
    if (!frame_wanted()) return;
    std::shared_ptr<const std::string> bytes = slot_->encoded(request_);
    if (!bytes) return;
    writing_ = true;
    in_flight_sequence_ = sequence_of(*bytes);
    ws_.binary(true);
    ws_.async_write(net::buffer(*bytes),
                    [self = shared_from_this(), bytes](beast::error_code error, std::size_t) {
                      self->writing_ = false;
                      if (error) return self->detach();
                      self->sent_sequence_ = self->in_flight_sequence_;
                      self->last_frame_sent_ = FrameSlot::Clock::now();
                      ++self->context_.metrics.frames_sent;
                      self->pump();
                    });
  }

  // Drops what is queued and closes with `code` once the write in flight, if any, is done (a
  // control message in flight is the queue's front, which its write still reads).
  void end_with(websocket::close_code code) {
    control_.erase(control_.begin() + (writing_control_ ? 1 : 0), control_.end());
    close_code_ = code;
    ended_ = true;
    pump();
  }

  void close() {
    if (closing_) return;
    closing_ = true;
    ws_.async_close(close_code_,
                    [self = shared_from_this()](beast::error_code) { self->detach(); });
  }

  void detach() {
    if (detached_) return;
    detached_ = true;
    slot_->detach(viewer_);
    if (counted_) --context_.metrics.viewers;
    beast::error_code ignored;
    timer_.cancel(ignored);
  }

  std::optional<RunRecord> run_;  // for the hello, then dropped
  websocket::stream<beast::tcp_stream> ws_;
  net::steady_timer timer_;
  http::request<http::string_body> upgrade_;
  SessionContext& context_;
  std::string id_;
  std::shared_ptr<FrameSlot> slot_;
  std::uint64_t viewer_;
  beast::flat_buffer buffer_;
  std::deque<std::string> control_;
  FrameRequest request_;
  double rate_hz_ = kDefaultRateHz;
  std::optional<RunState> state_;
  std::uint64_t sent_sequence_ = 0, in_flight_sequence_ = 0, dropped_sequence_ = 0;
  FrameSlot::Clock::time_point last_frame_sent_{};
  bool writing_control_ = false;  // the write in flight is control_.front()
  bool writing_ = false, ended_ = false, closing_ = false, detached_ = false, counted_ = false;
  bool scalars_sent_ = false;
  websocket::close_code close_code_ = websocket::close_code::normal;
  ConnectionCount count_;
};

}  // namespace

void serve_stream(tcp::socket socket, http::request<http::string_body> upgrade,
                  SessionContext& context, std::string id, std::shared_ptr<FrameSlot> slot,
                  std::uint64_t viewer, std::optional<RunRecord> run) {
  std::make_shared<StreamSession>(std::move(socket), std::move(upgrade), context, std::move(id),
                                  std::move(slot), viewer, std::move(run))
      ->start();
}

}  // namespace riser::server
