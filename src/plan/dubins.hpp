// Shortest forward paths of bounded curvature between two poses (Dubins, 1957):
// arcs of radius r and straight pieces, one of the six words LSL, RSR, LSR, RSL,
// RLR, LRL. Every word found is driven out to its end and kept only when it
// lands on the goal pose, so a slip in a closed form can cost a word, never a
// wrong curve (docs/planning.md, "Drivable reference line").
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "laneplan/types.hpp"

namespace laneplan::detail {

/// One piece of a Dubins path: +1 a left arc, -1 a right arc, 0 straight.
struct DubinsPiece {
  int turn = 0;
  double length = 0.0;  ///< metres along the piece
};

struct DubinsPath {
  Pose2 from;
  double radius = 0.0;
  std::array<DubinsPiece, 3> pieces{};
  double length = 0.0;  ///< metres, the pieces' sum
};

/// The shortest of the six words from `from` to `to` with turns of radius r > 0;
/// none when the poses are not finite.
std::optional<DubinsPath> shortest_dubins(const Pose2& from, const Pose2& to, double r);

/// Every word that exists (at most six), shortest first: where the shortest
/// collides, a longer one (the turn the other way round) may not.
std::vector<DubinsPath> dubins_words(const Pose2& from, const Pose2& to, double r);

/// The pose at distance s (0 .. length) along the path.
Pose2 dubins_at(const DubinsPath& path, double s);

/// Points along the path, at most `arc_step` apart along an arc and `line_step`
/// along a straight, the start and every piece's end included (so every point
/// lies on the curve).
std::vector<Pose2> sample_dubins(const DubinsPath& path, double arc_step, double line_step);

}  // namespace laneplan::detail
