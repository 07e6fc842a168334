#include "server/router.hpp"

#include <string_view>

#include "server/problem.hpp"

namespace riser::server {
namespace {

// The parts between slashes ("/a/b" -> "", "a", "b"). A plain loop: clang 14, which builds the
// fuzz targets, cannot compile libstdc++ 12's views::split.
std::vector<std::string_view> segments(std::string_view path) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t slash = path.find('/'); slash != std::string_view::npos;
       slash = path.find('/', start)) {
    parts.push_back(path.substr(start, slash - start));
    start = slash + 1;
  }
  parts.push_back(path.substr(start));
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
