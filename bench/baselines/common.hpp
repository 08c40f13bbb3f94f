// What every planner of the comparison (Sec. IV of the paper) shares: the status and
// the output of one query, and the helpers that turn a polyline into the 0.1 m path
// points that laneplan::compute_metrics scores.
//
// The baselines use only the public headers of laneplan (include/laneplan/): they are
// the benchmark's yardsticks, not part of the library.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "laneplan/types.hpp"

namespace laneplan::baselines {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// How a query ended. Expected failures are values, never exceptions.
enum class Status {
  kOk,
  kNoPath,        ///< start and goal are not connected
  kTimeout,       ///< an iteration or time limit was hit before a path was found
  kInvalidStart,  ///< start outside the map or not on a free cell
  kInvalidGoal,   ///< goal outside the map or not on a free cell
};

/// "ok", "no_path", "timeout", "invalid_start", "invalid_goal".
const char* to_string(Status status);

/// The result of one plan() call of any planner of the comparison.
struct PlanOutput {
  Status status = Status::kNoPath;
  /// Points every <= 0.1 m (start and goal exact at the ends), theta = direction of
  /// travel. Empty unless status is kOk.
  Path path;
  /// Search effort: settled grid cells (Dijkstra) or expanded states (hybrid A*).
  std::size_t expanded = 0;

  bool ok() const { return status == Status::kOk; }
};

/// The interface of the comparison. plan() is not const: a planner owns its per-query
/// buffers and reuses them (so one planner object serves one thread).
class BaselinePlanner {
 public:
  virtual ~BaselinePlanner() = default;
  /// Machine name: "dijkstra", "dijkstra_ss", "hybrid_astar_ss", "ours".
  virtual const char* name() const = 0;
  virtual PlanOutput plan(const Pose2& start, const Pose2& goal) = 0;
};

/// A polyline to path points: every segment split into equal pieces of at most
/// `spacing` metres, so the length of the points is the length of the polyline.
/// theta of a point = direction of the piece leaving it (the last point keeps the one
/// of the piece entering it). Repeated vertices are dropped.
Path densify(const std::vector<Point2>& polyline, double spacing = 0.1);

/// Drops interior vertices that lie on the straight line of their neighbours
/// (exactly collinear and same direction), e.g. runs of grid cells.
std::vector<Point2> merge_collinear(const std::vector<Point2>& polyline);

/// True when p lies on a StaticCell::kFree cell of the static layer (StaticCell::kObstacle outside
/// the grid).
inline bool is_free(const Map& map, Point2 p) { return map.static_cell(p) == StaticCell::kFree; }

}  // namespace laneplan::baselines
