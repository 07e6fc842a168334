#pragma once

// What a viewer asks of its stream, read from one of its text messages:
//   {"type": "subscribe", "rate_hz": R, "sections": [names], "quantise": B}
// with every member but the type optional (an absent member keeps its present value). A pure
// function of the text, so that the stream session only carries the answer out, and so that it
// can be fuzzed.

#include <string>
#include <string_view>
#include <variant>

#include "sim/run/frame.hpp"

namespace riser::server {

inline constexpr double kMinRateHz = 0.1;
inline constexpr double kMaxRateHz = 60.0;
inline constexpr double kDefaultRateHz = 10.0;

struct Subscription {
  double rate_hz = kDefaultRateHz;
  FrameRequest request;
};

// Why a message is not a subscription: the JSON pointer of the member at fault and what was
// expected, as the error message to the viewer carries them.
struct SubscriptionError {
  std::string pointer;
  std::string detail;
};

// The subscription `text` asks for, starting from `current`, or why it cannot be one. Never
// throws, whatever the text.
std::variant<Subscription, SubscriptionError> read_subscription(std::string_view text,
                                                                const Subscription& current);

}  // namespace riser::server
