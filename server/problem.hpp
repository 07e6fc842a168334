#pragma once

// Error responses as application/problem+json (RFC 9457): type, title, status, detail, and for
// bad input an "errors" array naming every offending field by its JSON pointer (RFC 6901) into
// the request body, or by its query parameter or header.

#include <string>
#include <vector>

#include "server/http_message.hpp"

namespace riser::server {

struct FieldProblem {
  enum class Where { body, query, header } where = Where::body;
  std::string name;  // a JSON pointer into the body, a query parameter or a header name
  std::string detail;
};

// `kind` names the problem type (e.g. "invalid-case"), a URI under /problems/ of this service.
Response problem(int status, const std::string& kind, const std::string& title,
                 const std::string& detail, const std::vector<FieldProblem>& errors = {});

}  // namespace riser::server
