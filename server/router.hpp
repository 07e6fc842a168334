#pragma once

// Routes a request to its handler by method and path pattern ("/api/v1/runs/{id}/pause": a
// {name} matches one path segment). A path no route knows is 404, a known path with another
// method is 405 with Allow; both as problem+json.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "server/http_message.hpp"

namespace riser::server {

using PathParams = std::map<std::string, std::string>;

class Router {
 public:
  using Handler = std::function<Response(const Request&, const PathParams&)>;

  struct Route {
    std::string method;
    std::string pattern;
    Handler handler;
  };

  void add(std::string method, std::string pattern, Handler handler);
  // Requests that match no route go here instead of a 404 when set (static files).
  void fallback(Handler handler) { fallback_ = std::move(handler); }
  Response route(const Request& request) const;
  const std::vector<Route>& routes() const { return routes_; }

 private:
  std::vector<Route> routes_;
  Handler fallback_;
};

}  // namespace riser::server
