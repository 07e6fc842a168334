#include "server/stream_protocol.hpp"

#include <nlohmann/json.hpp>

#include "server/api.hpp"
#include "server/json_text.hpp"

namespace riser::server {
namespace {

using Json = nlohmann::ordered_json;

std::string section_names() {
  std::string names;
  for (const FrameSection section : kFrameSections)
    names += (names.empty() ? "" : ", ") + std::string(section_name(section));
  return names;
}

Json sections_json() {
  struct Described {
    FrameSection section;
    const char* element;
    int components;
    const char* unit;
  };
  const Described described[] = {{FrameSection::position, "f32|u16", 2, "m"},
                                 {FrameSection::species, "u8", 1, "1"},
                                 {FrameSection::speed, "f32|u16", 1, "m/s"},
                                 {FrameSection::porosity, "f32|u16", 1, "1"},
                                 {FrameSection::gas_velocity, "f32|u16", 2, "m/s"},
                                 {FrameSection::pressure, "f32|u16", 1, "Pa"},
                                 {FrameSection::scalars, "f64", 1, ""},
                                 {FrameSection::matrices, "f64", 1, ""},
                                 {FrameSection::vertical_velocity, "f32|u16", 1, "m/s"}};
  Json list = Json::array();
  for (const Described& d : described) {
    list.push_back({{"id", static_cast<std::uint32_t>(d.section)},
                    {"name", section_name(d.section)},
                    {"element", d.element},
                    {"components", d.components},
                    {"unit", d.unit}});
  }
  return list;
}

Json scalars_json(const std::vector<SeriesValue>& latest) {
  Json list = Json::array();
  for (const SeriesValue& value : latest)
    list.push_back({{"name", value.name}, {"unit", value.unit}});
  return list;
}

Json matrices_json(const std::shared_ptr<const std::vector<SeriesMatrixInfo>>& matrices) {
  Json list = Json::array();
  if (!matrices) return list;
  for (const SeriesMatrixInfo& matrix : *matrices) {
    list.push_back(
        {{"name", matrix.name},
         {"unit", matrix.unit},
         {"axis",
          {{"name", matrix.axis_name}, {"unit", matrix.axis_unit}, {"values", matrix.axis}}}});
  }
  return list;
}

Json hello_json(const RunRecord& status) {
  const Json spec = Json::parse(status.case_json, nullptr, false);
  Json hello{{"type", "hello"}, {"run", status.id}, {"state", state_name(status.state)}};
  if (spec.is_object()) {
    hello["domain"] = spec.value("domain", Json::object());
    const Json gas = spec.value("gas", Json());
    hello["grid"] = gas.is_object() ? gas.value("grid", Json()) : Json();
    hello["species"] = spec.value("species", Json::array());
  }
  hello["scalars"] = scalars_json(status.latest);
  hello["matrices"] = matrices_json(status.matrices);
  hello["sections"] = sections_json();
  hello["frame_header_bytes"] = kFrameHeaderBytes;
  hello["section_entry_bytes"] = kFrameSectionEntryBytes;
  hello["rate_hz"] = kDefaultRateHz;
  hello["limits"] = {{"rate_hz", {kMinRateHz, kMaxRateHz}}};
  return hello;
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
    next.request.quantise = quantise->get<bool>();
  }
  return next;
}

std::string hello_message(const RunRecord& run) {
  return json_text(hello_json(run));
}

std::string subscribed_message(const Subscription& subscription) {
  Json names = Json::array();
  for (const FrameSection section : subscription.request.sections)
    names.push_back(section_name(section));
  return json_text(Json{{"type", "subscribed"},
                        {"rate_hz", subscription.rate_hz},
                        {"sections", names},
                        {"quantise", subscription.request.quantise}});
}

std::string error_message(const SubscriptionError& error) {
  return json_text(Json{{"type", "error"}, {"pointer", error.pointer}, {"detail", error.detail}});
}

std::string scalars_message(const RunRecord& run) {
  return json_text(Json{{"type", "scalars"},
                        {"scalars", scalars_json(run.latest)},
                        {"matrices", matrices_json(run.matrices)}});
}

std::string status_message(const RunRecord& run) {
  return R"({"type":"status","run":)" + run_json(run, false) + "}";
}

std::string ended_message(const std::optional<RunRecord>& run) {
  if (!run)
    return json_text(
        Json{{"type", "ended"}, {"state", "deleted"}, {"reason", "the run was deleted"}});
  return json_text(Json{{"type", "ended"},
                        {"state", state_name(run->state)},
                        {"reason", run->reason.empty() ? Json() : Json(run->reason)}});
}

}  // namespace riser::server
