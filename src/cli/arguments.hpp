// Conversions of command-line values that need no file: numbers, poses, blocked
// polygons, picture regions. A bad value is a UsageError naming the option and
// quoting the text, so that it fails before any map is loaded.
#pragma once

#include <string>

#include "laneplan/map_data.hpp"
#include "laneplan/types.hpp"

namespace laneplan::cli {

/// One decimal number, blanks around it allowed; no hex, no "inf" or "nan".
bool parse_number(std::string token, double& value);

/// "X,Y" or "X,Y,THETA" (finite numbers, nothing else); option names the flag.
Pose2 parse_pose(const std::string& option, const std::string& text, bool* heading = nullptr);

/// A blocked polygon "X1,Y1 X2,Y2 X3,Y3 ..." (3 or more points).
Ring parse_polygon(const std::string& text);

/// "MIN_X,MIN_Y,MAX_X,MAX_Y" (finite numbers, max above min).
Bounds2 parse_region(const std::string& text);

}  // namespace laneplan::cli
