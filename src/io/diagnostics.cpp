// Diagnostics: the one format every loader, `laneplan validate` and MapError share.
#include <algorithm>
#include <sstream>
#include <string>

#include "io/parts.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"

namespace laneplan::io {

namespace {

// "-" when the problem is not tied to one feature, so the line always has four
// colon-separated fields and stays easy to grep.
std::string feature_field(long index, const std::string& id) {
  std::string out = index < 0 ? std::string("-") : std::to_string(index);
  if (!id.empty()) out += "(" + id + ")";
  return out;
}

}  // namespace

const char* to_string(Severity severity) {
  return severity == Severity::kError ? "error" : "warning";
}

std::string Diagnostic::format() const {
  const std::string where = file.empty() ? std::string("<memory>") : file;
  const char* level = to_string(severity);
  return where + ":" + feature_field(feature_index, feature_id) + ":" + level + ": " + message;
}

bool has_errors(const Diagnostics& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::kError; });
}

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void throw_first_error(const Diagnostics& diagnostics) {
  for (const Diagnostic& d : diagnostics) {
    if (d.severity == Severity::kError) {
      throw MapError(d.file, d.feature_index, d.feature_id, d.message);
    }
  }
}

}  // namespace laneplan::io
