#include "cli/arguments.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "laneplan/error.hpp"

namespace laneplan::cli {
namespace {

/// Comma-separated finite numbers; false for an empty text, a trailing comma or
/// any token that is not a number.
bool parse_numbers(const std::string& text, std::vector<double>& values) {
  std::stringstream in(text);
  std::string token;
  bool ok = !text.empty() && text.back() != ',';
  while (ok && std::getline(in, token, ',')) {
    double v = 0.0;
    ok = parse_number(token, v);
    values.push_back(v);
  }
  return ok;
}

}  // namespace

// from_chars with the general format reads neither hex nor a leading '+'.
bool parse_number(std::string token, double& value) {
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  while (!token.empty() && blank(token.back())) token.pop_back();
  std::size_t begin = 0;
  while (begin < token.size() && blank(token[begin])) ++begin;
  if (begin < token.size() && token[begin] == '+') ++begin;
  const char* first = token.data() + begin;
  const char* last = token.data() + token.size();
  const auto [end, ec] = std::from_chars(first, last, value, std::chars_format::general);
  return first != last && ec == std::errc() && end == last && std::isfinite(value);
}

Pose2 parse_pose(const std::string& option, const std::string& text, bool* heading) {
  std::vector<double> values;
  if (!parse_numbers(text, values) || values.size() < 2 || values.size() > 3) {
    throw UsageError(option + " \"" + text +
                     "\": expected X,Y or X,Y,THETA (2 or 3 finite numbers separated by commas)");
  }
  if (heading != nullptr) *heading = values.size() == 3;
  return {values[0], values[1], values.size() == 3 ? values[2] : 0.0};
}

Ring parse_polygon(const std::string& text) {
  std::stringstream in(text);
  std::string token;
  Ring ring;
  while (in >> token) {
    const std::string option = "--block point " + std::to_string(ring.size());
    const Pose2 p = parse_pose(option, token);
    if (std::count(token.begin(), token.end(), ',') != 1) {
      std::string message = option;
      message += " \"" + token + "\": expected X,Y";
      throw UsageError(message);
    }
    ring.push_back({p.x, p.y});
  }
  if (ring.size() < 3)
    throw UsageError("--block \"" + text +
                     "\": expected 3 or more points \"X1,Y1 X2,Y2 X3,Y3 ...\"");
  return ring;
}

Bounds2 parse_region(const std::string& text) {
  std::vector<double> v;
  if (!parse_numbers(text, v) || v.size() != 4 || !(v[2] > v[0] && v[3] > v[1])) {
    throw UsageError("--png-region \"" + text +
                     "\": expected MIN_X,MIN_Y,MAX_X,MAX_Y with MAX above MIN (metres)");
  }
  return {v[0], v[1], v[2], v[3]};
}

}  // namespace laneplan::cli
