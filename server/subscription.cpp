#include "server/subscription.hpp"

#include <nlohmann/json.hpp>

namespace riser::server {
namespace {

using Json = nlohmann::json;

std::string section_names() {
  std::string names;
  for (const FrameSection section : kFrameSections)
    names += (names.empty() ? "" : ", ") + std::string(section_name(section));
  return names;
}

}  // namespace

std::variant<Subscription, SubscriptionError> read_subscription(std::string_view text,
                                                                const Subscription& current) {
  const Json message = Json::parse(text, nullptr, false);
  const auto member = [&message](const char* key) -> const Json* {
    const auto found = message.find(key);
    return found == message.end() ? nullptr : &*found;
  };
  const Json* type = message.is_object() ? member("type") : nullptr;
  if (type == nullptr || !type->is_string() || type->get_ref<const std::string&>() != "subscribe")
    return SubscriptionError{"/type", "expected a JSON object {\"type\": \"subscribe\", ...}"};
  Subscription next = current;
  if (const Json* rate = member("rate_hz")) {
    if (!rate->is_number() || !(rate->get<double>() >= kMinRateHz) ||
        !(rate->get<double>() <= kMaxRateHz))
      return SubscriptionError{"/rate_hz", "expected a number in [0.1, 60] frames per second"};
    next.rate_hz = rate->get<double>();
  }
  if (const Json* sections = member("sections")) {
    if (!sections->is_array())
      return SubscriptionError{"/sections", "expected an array of section names"};
    next.request.sections.clear();
    for (std::size_t k = 0; k < sections->size(); ++k) {
      const Json& name = (*sections)[k];
      const std::optional<FrameSection> section =
          name.is_string() ? section_named(name.get_ref<const std::string&>()) : std::nullopt;
      if (!section)
        return SubscriptionError{"/sections/" + std::to_string(k),
                                 "expected one of " + section_names()};
      next.request.sections.push_back(*section);
    }
  }
  if (const Json* quantise = member("quantise")) {
    if (!quantise->is_boolean()) return SubscriptionError{"/quantise", "expected true or false"};
    next.request.quantise_fields = quantise->get<bool>();
  }
  return next;
}

}  // namespace riser::server
