// The viewer's static files, served at / from the web directory. No path taken from a request
// can name a file outside it: dot segments, empty segments, backslashes and NULs are refused, and
// the resolved file (symbolic links followed) must lie inside the directory.

#include <algorithm>

#include "server/api.hpp"
#include "server/api_support.hpp"
#include "server/problem.hpp"
#include "server/request_target.hpp"

namespace riser::server {
namespace {

namespace fs = std::filesystem;

std::string_view content_type_of(const fs::path& file) {
  const std::string extension = file.extension().string();
  if (extension == ".html") return "text/html; charset=utf-8";
  if (extension == ".js" || extension == ".mjs") return "text/javascript; charset=utf-8";
  if (extension == ".css") return "text/css; charset=utf-8";
  if (extension == ".json") return "application/json";
  if (extension == ".svg") return "image/svg+xml";
  if (extension == ".png") return "image/png";
  if (extension == ".ico") return "image/x-icon";
  return "application/octet-stream";
}

// A request path is safe when no segment is empty (but the last), ".", ".." or holds a
// backslash or NUL; the file must then also be a regular file inside `root`.
std::optional<fs::path> inside(const fs::path& root, std::string_view relative) {
  fs::path path = root;
  const std::vector<std::string> parts = split_list(relative, '/');
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    if (part.empty() && k + 1 == parts.size()) break;
    if (part.empty() || part == "." || part == ".." ||
        part.find_first_of(std::string("\\\0", 2)) != std::string::npos)
      return std::nullopt;
    path /= part;
  }
  return regular_file_inside(root, path);
}

}  // namespace

Response Api::static_file(const Request& request) const {
  const auto not_found = [&] {
    return problem(404, "not-found", "Not found", "no resource at " + request.path);
  };
  if (request.method != "GET" || config_.web_dir.empty() || request.path.starts_with("/api/"))
    return not_found();
  std::string relative = request.path.substr(1);
  if (relative.empty() || relative.ends_with('/')) relative += "index.html";
  const std::optional<fs::path> file = inside(config_.web_dir, relative);
  if (!file) return not_found();
  return file_response(*file, std::string(content_type_of(*file)));
}

}  // namespace riser::server
