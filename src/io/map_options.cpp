#include "laneplan/map_options.hpp"

#include <cmath>
#include <sstream>

#include "laneplan/error.hpp"

namespace laneplan {

const char* to_string(ConnectMode mode) {
  switch (mode) {
    case ConnectMode::kGeometry:
      return "geometry";
    case ConnectMode::kNodes:
      return "nodes";
    case ConnectMode::kBoth:
      return "both";
  }
  return "?";
}

std::optional<ConnectMode> parse_connect_mode(const std::string& text) {
  for (const ConnectMode mode : {ConnectMode::kGeometry, ConnectMode::kNodes, ConnectMode::kBoth}) {
    if (text == to_string(mode)) return mode;
  }
  return std::nullopt;
}

const std::vector<MapParameterSpec>& map_parameter_specs() {
  static const std::vector<MapParameterSpec> specs = {
      {"connect_angle_deg", "deg", 0, 180, false, true, &MapOptions::connect_angle_deg,
       "alpha_min of Eq. (2): max heading change from a lane to its successor"},
      {"connect_distance", "m", 0, 100, false, true, &MapOptions::connect_distance,
       "d_min of Eq. (2): max gap from a lane end to a successor start"},
      {"reverse_angle_deg", "deg", 90, 180, true, true, &MapOptions::reverse_angle_deg,
       "theta_threshold of Alg. 1: min heading difference of reverse lanes"},
      {"reverse_distance", "m", 0, 1000, false, true, &MapOptions::reverse_distance,
       "d_threshold of Alg. 1: max lateral distance of reverse lanes"},
      {"robot_radius", "m", 0, 10, true, true, &MapOptions::robot_radius,
       "obstacle inflation of the static layer"},
      {"potential_sigma", "m", 0, 100, false, true, &MapOptions::potential_sigma,
       "sigma of Eq. (4)"},
      {"potential_max", "", 0, 65535, false, true, &MapOptions::potential_max, "p0 of Eq. (4)"},
      {"grid_resolution", "m", 0.005, 5, true, true, &MapOptions::grid_resolution,
       "cell size of rasterised layers"},
      {"potential_weight", "", 0, 100, true, true, &MapOptions::potential_weight,
       "w of the grid step cost length x (1 + w p/p0) inside intersections"},
  };
  return specs;
}

std::string range_text(const MapParameterSpec& spec) {
  std::ostringstream out;
  out << (spec.min_inclusive ? "[" : "(") << spec.min << ", " << spec.max
      << (spec.max_inclusive ? "]" : ")");
  if (spec.unit[0] != '\0') out << " " << spec.unit;
  return out.str();
}

bool in_range(const MapParameterSpec& spec, double value) {
  if (!std::isfinite(value)) return false;
  const bool lo = spec.min_inclusive ? value >= spec.min : value > spec.min;
  const bool hi = spec.max_inclusive ? value <= spec.max : value < spec.max;
  return lo && hi;
}

void validate(const MapOptions& options) {
  for (const auto& spec : map_parameter_specs()) {
    const double value = options.*spec.field;
    if (!in_range(spec, value)) {
      std::ostringstream out;
      out << "map option " << spec.key << " = " << value << " is out of range " << range_text(spec);
      throw UsageError(out.str());
    }
  }
}

}  // namespace laneplan
