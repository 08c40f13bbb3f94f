// Coverage for cleaning (docs/coverage.md): a tour that drives every lane that is
// cleaned, boustrophedon sweeps of areas, and one mission that sweeps areas in the
// order of least transit, every transit planned by the Planner (traffic rules hold
// between areas).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "laneplan/types.hpp"

namespace laneplan {

// --- every lane: the directed rural-postman tour ------------------------------------

/// Which lanes a tour must drive.
enum class TourLanes {
  kPassages,  ///< every usable lane whose midpoint lies outside every intersection
              ///< (the passages are what gets cleaned; turning lanes only where the
              ///< route needs them)
  kAll,       ///< every usable lane
};

/// "passages", "all".
const char* to_string(TourLanes lanes);

struct LaneTourOptions {
  /// DEFAULT: kPassages
  TourLanes lanes = TourLanes::kPassages;
  /// Where the tour starts and ends, joined to it by planned legs (cuts, the
  /// usual cases). Absent: a closed route on the lanes. DEFAULT: absent
  std::optional<Pose2> start;
};

struct LaneTour {
  /// kOk, or why not: kNoPath (nothing to drive, or the start cannot reach the
  /// tour and come back) or the start's status (kStartOutsideMap, ...).
  PlanStatus status = PlanStatus::kNoPath;
  std::string message;
  /// The whole route: the closed tour, with a start the legs to it and back.
  Path path;
  /// Every lane driven, in driving order, repeats included.
  std::vector<LaneIndex> lanes;
  double length = 0.0;  ///< metres, of path
  double cost = 0.0;    ///< what was minimised (lane costs, gaps, the legs' costs)
  /// The closed tour's cost (without the legs to and from the start).
  double tour_cost = 0.0;
  /// A lower bound on any closed route driving the required lanes: the better
  /// of balance_bound and the balancing's linear program with connectivity cuts
  /// (the route must be connected; docs/coverage.md).
  double bound = 0.0;
  /// Their costs plus the minimum-cost balancing of their ends to their starts.
  double balance_bound = 0.0;
  double gap = 0.0;  ///< tour_cost - bound (0: the tour is optimal)
  /// Metres driven that are not the first pass over a required lane.
  double deadhead = 0.0;
  std::size_t required = 0;      ///< required lanes driven
  double required_length = 0.0;  ///< their metres
  /// Parts of the balanced graph before they were joined (1: tour_cost == bound).
  std::size_t parts = 0;
  /// Required lanes that no closed route with the others can drive (not strongly
  /// connected to them): listed, not driven.
  std::vector<LaneIndex> unreachable;
  /// The legs from the start to the tour and back (with a start only).
  std::optional<PlanResult> leg_out, leg_back;

  bool ok() const { return status == PlanStatus::kOk; }
};

/// The directed rural-postman tour of the planner's map (docs/coverage.md).
/// Never throws for a map or start: failures are statuses.
LaneTour plan_lane_tour(const Planner& planner, const LaneTourOptions& options = {});

// --- areas: boustrophedon sweeps, one mission -----------------------------------------

struct MissionOptions {
  /// Ids of the areas to sweep (passable areas: parking, passage, intersection).
  std::vector<std::string> areas;
  /// Distance between swaths, the cleaning width. Unit: metres. Range: (0, 100].
  /// DEFAULT: 0.7
  double width = 0.7;
  /// Swath direction in radians; absent: per area the direction with the fewest
  /// turns. DEFAULT: absent
  std::optional<double> angle;
  /// Where the mission starts and ends. Absent: it starts at the first sweep
  /// and ends at the last. DEFAULT: absent
  std::optional<Pose2> start;
  /// Up to this many areas the order is exact (dynamic programming); beyond,
  /// nearest neighbour, local search (runs moved or reversed, directions flipped)
  /// and 40 restarts from random double-bridge changes. Range: [1, 16].
  /// DEFAULT: 12
  int exact_limit = 12;
};

/// The sweep of one area and its figures.
struct AreaCoverage {
  std::string id;                           ///< the area's id
  std::size_t area = 0;                     ///< index into MapData::areas
  double angle = 0.0;                       ///< swath direction used, radians
  bool reversed = false;                    ///< swept from its sweep's last point to its first
  std::vector<Ring> cells;                  ///< boustrophedon cells
  std::vector<std::vector<Point2>> swaths;  ///< in the order swept
  std::size_t grid_cells = 0;  ///< static-layer cells of the area that are not obstacle
  std::size_t covered = 0;     ///< of those, within width/2 of the sweep
  double coverage = 0.0;       ///< covered / grid_cells
  double overlap = 0.0;        ///< swept area over covered area, minus 1
  double length = 0.0;         ///< metres of the sweep
  int turns = 0;
  std::vector<Point2> uncovered;  ///< centres of the cells left out
};

/// What a stretch of Mission::path is.
enum class PartKind { kSweep, kTransit };

/// "sweep", "transit".
const char* to_string(PartKind kind);

struct MissionPart {
  PartKind kind = PartKind::kSweep;
  std::size_t first_point = 0;  ///< path[first_point .. last_point]
  std::size_t last_point = 0;
  double length = 0.0;  ///< metres
  /// Sweep: index into Mission::areas. Transit: the area it leads to
  /// (Mission::areas.size() for the way back to the start).
  std::size_t area = 0;
  std::optional<PlanResult> transit;  ///< the planner's answer, for a transit
};

struct Mission {
  PlanStatus status = PlanStatus::kNoPath;
  std::string message;
  Path path;
  std::vector<MissionPart> parts;   ///< in driving order
  std::vector<AreaCoverage> areas;  ///< in the order swept
  bool order_exact = false;         ///< the visiting order is the optimum
  double sweep_length = 0.0;        ///< metres
  double transit_length = 0.0;
  double transit_cost = 0.0;  ///< what the order minimised
  double length = 0.0;
  int turns = 0;
  double coverage = 0.0;  ///< covered / grid cells, all areas together
  double overlap = 0.0;

  bool ok() const { return status == PlanStatus::kOk; }
};

/// Sweeps the areas and joins them in the order of least transit cost, each
/// transit a Planner::plan. Throws UsageError for an unknown or obstacle area
/// id, a width out of range or larger than an area, an area without free space
/// or options out of range; a start or transit that fails is a status.
Mission plan_mission(const Planner& planner, const MissionOptions& options);

}  // namespace laneplan
