#include "server/router.hpp"

#include <ranges>
#include <string_view>

#include "server/problem.hpp"

namespace riser::server {
namespace {

std::vector<std::string_view> segments(std::string_view path) {
  std::vector<std::string_view> parts;
  for (const auto part : std::views::split(path, '/'))
    parts.emplace_back(part.begin(), part.end());
  return parts;
}

bool matches(std::string_view pattern, std::string_view path, PathParams& params) {
  const std::vector<std::string_view> want = segments(pattern);
  const std::vector<std::string_view> have = segments(path);
  if (want.size() != have.size()) return false;
  PathParams found;
  for (std::size_t k = 0; k < want.size(); ++k) {
    if (want[k].starts_with('{') && want[k].ends_with('}')) {
      if (have[k].empty()) return false;
      found.emplace(std::string(want[k].substr(1, want[k].size() - 2)), std::string(have[k]));
    } else if (want[k] != have[k]) {
      return false;
    }
  }
  params = std::move(found);
  return true;
}

}  // namespace

void Router::add(std::string method, std::string pattern, Handler handler) {
  routes_.push_back({std::move(method), std::move(pattern), std::move(handler)});
}

Response Router::route(const Request& request) const {
  std::string allowed;
  for (const Route& route : routes_) {
    PathParams params;
    if (!matches(route.pattern, request.path, params)) continue;
    if (route.method == request.method) return route.handler(request, params);
    allowed += (allowed.empty() ? "" : ", ") + route.method;
  }
  if (!allowed.empty()) {
    return problem(405, "method-not-allowed", "Method not allowed",
                   request.method + " is not allowed on " + request.path + "; allowed: " + allowed)
        .with_header("Allow", allowed);
  }
  if (fallback_) return fallback_(request, {});
  return problem(404, "not-found", "Not found", "no resource at " + request.path);
}

}  // namespace riser::server
