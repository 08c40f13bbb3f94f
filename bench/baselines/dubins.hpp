// Dubins paths (Dubins 1957): the shortest forward-only path between two poses for
// a vehicle with a minimum turning radius, made of three pieces, each a left arc (L),
// a right arc (R) or a straight (S). The shortest is one of six words: LSL, RSR, LSR,
// RSL, RLR, LRL. Hybrid A* uses it as its heuristic and for its analytic shot.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "laneplan/types.hpp"

namespace laneplan::baselines {

enum class DubinsWord { kLSL, kRSR, kLSR, kRSL, kRLR, kLRL };

/// "LSL", ...
const char* to_string(DubinsWord word);

struct DubinsPath {
  Pose2 start;
  double radius = 1.0;  ///< metres
  DubinsWord word = DubinsWord::kLSL;
  /// Lengths of the three pieces in units of the radius (arcs: angles in radians).
  std::array<double, 3> pieces = {0.0, 0.0, 0.0};

  /// Total length. Unit: metres.
  double length() const { return (pieces[0] + pieces[1] + pieces[2]) * radius; }
  /// The pose after s metres along the path, s in [0, length()] (clamped).
  Pose2 at(double s) const;
  /// Poses every <= step metres, both ends included.
  std::vector<Pose2> sample(double step) const;
};

/// The path of one word from a to b, or nothing when the word has no solution.
/// radius > 0 (metres).
std::optional<DubinsPath> dubins_word(const Pose2& a, const Pose2& b, double radius,
                                      DubinsWord word);

/// The shortest of the six words (there is always one).
DubinsPath dubins_shortest(const Pose2& a, const Pose2& b, double radius);

}  // namespace laneplan::baselines
