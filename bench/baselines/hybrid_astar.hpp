// "Hybrid-A*-in-SS": hybrid A* (Dolgov, Thrun, Montemerlo, Diebel 2008) with a cost for
// deviating from the road network, the state of the art the paper compares against.
//
// States are continuous (x, y, theta) poses, pruned per discrete cell (cell_size) and
// heading bin (heading_bins). Each expansion applies three forward motion primitives
// of a differential-drive robot that keeps a minimum turning radius: straight, left
// arc, right arc, each `step` metres long. A primitive is kept when every point of it
// (sampled at half the static layer resolution) lies on a StaticCell::kFree cell of the static
// layer (obstacles there are already inflated by the robot radius).
//
// g = path length + c_g x deviation, deviation = integral over the path of the
// distance to the nearest lane, saturated at deviation_band (trapezoid rule over the
// samples of each primitive). Unit of the deviation: metre x metre, i.e. C_G is "per
// metre travelled per metre away from the road network".
// h = max(length of the obstacle-free Dubins path to the goal pose, 8-connected grid
// cost to the goal with obstacles): one full grid Dijkstra from the goal per query, on
// a grid of heuristic_cell (a coarse cell is passable when any static layer cell in it
// is StaticCell::kFree). With heuristic_deviation (the default) the grid cost includes the
// deviation term as well, per metre 1 + C_G x (the smallest lane distance in the
// cell): still a lower bound of g's cost per metre, but informed about the road
// network. Without it (plain grid distance) the search expands every state whose
// straight-across-the-parking-rows estimate beats the path along the lanes, and runs
// into its limits on the garage (see bench/README.md).
//
// Termination: a popped state within shot_distance of the goal tries the analytic
// Dubins shot to the goal pose; a collision-free shot ends the search. A popped state
// within goal_tolerance of the goal ends it too: the Dubins shot when that is
// collision-free, else the straight segment to the goal point. The goal heading is the
// theta of the goal pose; the start heading the theta of the start pose.
#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "baselines/common.hpp"
#include "baselines/grid_dijkstra.hpp"
#include "baselines/lane_distance.hpp"
#include "laneplan/map.hpp"

namespace laneplan::baselines {

struct HybridAStarOptions {
  /// Minimum turning radius of the robot. Unit: metres. Range: (0, inf). DEFAULT: 0.5
  double turning_radius = 0.5;
  /// Heading bins of the state lattice (5 degrees each). Range: [4, 720]. DEFAULT: 72
  int heading_bins = 72;
  /// Side of a state cell (x, y pruning). Coarser than the 0.05 m static layer: at
  /// 0.05 m the 72 x 3.8 M states of the garage do not fit a planning budget.
  /// Unit: metres. DEFAULT: 0.1
  double cell_size = 0.1;
  /// Arc length of one motion primitive; just over the cell diagonal (0.1414 m), so
  /// that every primitive leaves the cell it starts in. Unit: metres. DEFAULT: 0.15
  double step = 0.15;
  /// C_G: cost per metre travelled per metre of distance to the nearest lane.
  /// Unit: 1/metre. DEFAULT: 1
  double c_g = 1.0;
  /// Distances to the nearest lane above this count as this. Unit: metres. DEFAULT: 5
  double deviation_band = 5.0;
  /// Goal reached when a popped state is this close to the goal point.
  /// Unit: metres. DEFAULT: 0.1
  double goal_tolerance = 0.1;
  /// The analytic Dubins shot is tried from every popped state at most this far from
  /// the goal point (a longer shot would cross the parking rows and ignore the road
  /// network). Unit: metres. DEFAULT: 3
  double shot_distance = 3.0;
  /// Cell of the grid of the obstacle heuristic. Unit: metres. DEFAULT: 0.1
  double heuristic_cell = 0.1;
  /// Include the deviation cost (C_G x lane distance) in the grid heuristic.
  /// DEFAULT: true
  bool heuristic_deviation = true;
  /// Expansions before giving up with kTimeout. Range: [1, inf). DEFAULT: 2000000
  std::int64_t max_iterations = 2000000;
  /// Wall time before giving up with kTimeout (the grid heuristic included).
  /// Unit: seconds. DEFAULT: 10
  double time_limit = 10.0;
};

class HybridAStarPlanner : public BaselinePlanner {
 public:
  /// field: a lane distance field with band >= options.deviation_band, or null to
  /// compute one here. Throws std::invalid_argument for options out of range.
  HybridAStarPlanner(std::shared_ptr<const Map> map, HybridAStarOptions options = {},
                     std::shared_ptr<const LaneDistanceField> field = nullptr);
  const char* name() const override { return "hybrid_astar_ss"; }
  PlanOutput plan(const Pose2& start, const Pose2& goal) override;
  const HybridAStarOptions& options() const { return options_; }
  /// Wall time of the grid heuristic of the last query. Unit: seconds.
  double heuristic_seconds() const { return heuristic_s_; }

 private:
  struct Node {
    double x, y, theta;
    double g;
    std::int32_t parent;
    std::int8_t primitive;  ///< -1: the start node
    bool closed;
  };
  struct Entry {
    double f;
    std::int32_t node;
  };
  /// The heap order of the open list: smallest f on top.
  static bool entry_after(const Entry& a, const Entry& b) { return a.f > b.f; }
  struct Sample {
    double dx, dy, dtheta;  ///< in the frame of the primitive's start pose
  };

  bool pose_free(double x, double y) const;
  double deviation_at(double x, double y) const;
  std::uint64_t state_key(double x, double y, double theta) const;
  double heuristic(double x, double y, double theta, const Pose2& goal) const;
  /// Deviation integral of a sampled stretch, or < 0 when a sample is not free.
  double check_poses(const std::vector<Pose2>& poses) const;
  void build_path(std::int32_t last, const std::vector<Pose2>& tail, PlanOutput& out) const;
  /// The analytic shot from node `id` to the goal (or the last free straight
  /// segment within goal_tolerance): true, with out's path, when one is free.
  bool reach_goal(std::int32_t id, const Pose2& goal, PlanOutput& out) const;
  /// Pushes the successors of node `id` by every motion primitive that stays free.
  void expand(std::int32_t id, const Pose2& goal);

  std::shared_ptr<const Map> map_;
  HybridAStarOptions options_;
  std::shared_ptr<const LaneDistanceField> field_;
  GridView grid_;
  std::vector<std::uint8_t> coarse_cells_;  ///< the heuristic's grid (StaticCell values)
  GridFrame coarse_;                        ///< its frame
  GridSearch heuristic_search_;
  std::vector<std::vector<Sample>> primitives_;  ///< samples after the start, end last
  std::vector<double> primitive_turn_;           ///< heading change of each primitive
  int state_cols_ = 0, state_rows_ = 0;
  // Per-query buffers, reused.
  std::vector<Node> nodes_;
  std::vector<Entry> open_;
  std::unordered_map<std::uint64_t, std::int32_t> best_;  ///< state -> its cheapest node
  double heuristic_s_ = 0.0;
};

}  // namespace laneplan::baselines
