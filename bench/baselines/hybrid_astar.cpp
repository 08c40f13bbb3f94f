#include "baselines/hybrid_astar.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "baselines/dubins.hpp"

namespace laneplan::baselines {
namespace {

using Clock = std::chrono::steady_clock;

double wrap_2pi(double a) {
  a = std::fmod(a, 2.0 * M_PI);
  return a < 0.0 ? a + 2.0 * M_PI : a;
}

std::shared_ptr<const LaneDistanceField> field_for(const Map& map, const HybridAStarOptions& o,
                                                   std::shared_ptr<const LaneDistanceField> field) {
  if (field) {
    if (field->band() < o.deviation_band) {
      throw std::invalid_argument("HybridAStarPlanner: lane distance band below deviation_band");
    }
    return field;
  }
  return std::make_shared<const LaneDistanceField>(map, o.deviation_band);
}

void check(const HybridAStarOptions& o) {
  auto bad = [](const char* what) {
    throw std::invalid_argument(std::string("HybridAStarOptions: ") + what + " out of range");
  };
  if (!(o.turning_radius > 0.0)) bad("turning_radius");
  if (o.heading_bins < 4 || o.heading_bins > 720) bad("heading_bins");
  if (!(o.cell_size > 0.0)) bad("cell_size");
  if (!(o.step > 0.0)) bad("step");
  if (!(o.c_g >= 0.0)) bad("c_g");
  if (!(o.deviation_band > 0.0)) bad("deviation_band");
  if (!(o.goal_tolerance > 0.0)) bad("goal_tolerance");
  if (!(o.shot_distance >= 0.0)) bad("shot_distance");
  if (o.max_iterations < 1) bad("max_iterations");
  if (!(o.time_limit > 0.0)) bad("time_limit");
  if (!(o.heuristic_cell > 0.0)) bad("heuristic_cell");
}

/// The static layer at a coarser cell size; a coarse cell is StaticCell::kFree when any cell
/// whose centre lies in it is, so that the grid distance stays optimistic. Its cells
/// (StaticCell values, row-major) go to `cells`.
GridFrame coarsen(const GridView& fine_view, double cell, std::vector<std::uint8_t>& cells) {
  const GridFrame& fine = fine_view.frame();
  GridFrame g;
  g.resolution = cell;
  g.origin = fine.origin;
  g.width = std::max(1, static_cast<int>(std::ceil(fine.width * fine.resolution / cell)));
  g.height = std::max(1, static_cast<int>(std::ceil(fine.height * fine.resolution / cell)));
  cells.assign(g.cell_count(), static_cast<std::uint8_t>(StaticCell::kObstacle));
  for (int r = 0; r < fine.height; ++r) {
    const int cr = std::min(g.height - 1, static_cast<int>((r + 0.5) * fine.resolution / cell));
    for (int c = 0; c < fine.width; ++c) {
      if (fine_view.at(c, r) != StaticCell::kFree) continue;
      const int cc = std::min(g.width - 1, static_cast<int>((c + 0.5) * fine.resolution / cell));
      cells[g.index(cc, cr)] = static_cast<std::uint8_t>(StaticCell::kFree);
    }
  }
  return g;
}

/// C_G x the smallest saturated lane distance over the free fine cells of each
/// coarse cell: the heuristic's extra cost factor.
std::vector<float> coarse_factors(const GridView& fine_view, const GridFrame& coarse,
                                  const LaneDistanceField& field, const HybridAStarOptions& o) {
  const GridFrame& fine = fine_view.frame();
  std::vector<float> f(static_cast<std::size_t>(coarse.width) * coarse.height,
                       static_cast<float>(o.deviation_band));
  for (int r = 0; r < fine.height; ++r) {
    const int cr = std::min(coarse.height - 1,
                            static_cast<int>((r + 0.5) * fine.resolution / coarse.resolution));
    for (int c = 0; c < fine.width; ++c) {
      if (fine_view.at(c, r) != StaticCell::kFree) continue;
      const int cc = std::min(coarse.width - 1,
                              static_cast<int>((c + 0.5) * fine.resolution / coarse.resolution));
      float& v = f[static_cast<std::size_t>(cr) * coarse.width + cc];
      v = std::min(v, field.at(c, r));
    }
  }
  for (float& v : f)
    v = static_cast<float>(o.c_g * std::min(static_cast<double>(v), o.deviation_band));
  return f;
}

}  // namespace

HybridAStarPlanner::HybridAStarPlanner(std::shared_ptr<const Map> map, HybridAStarOptions options,
                                       std::shared_ptr<const LaneDistanceField> field)
    : map_(std::move(map)),
      options_((check(options), options)),
      field_(field_for(*map_, options_, std::move(field))),
      grid_(map_->static_layer()),
      coarse_(coarsen(grid_, options_.heuristic_cell, coarse_cells_)),
      heuristic_search_(
          coarse_,
          [this](int c, int r) {
            return coarse_cells_[coarse_.index(c, r)] ==
                   static_cast<std::uint8_t>(StaticCell::kFree);
          },
          options_.heuristic_deviation ? coarse_factors(grid_, coarse_, *field_, options_)
                                       : std::vector<float>{}) {
  // Primitives in the frame of their start pose: sampled at half the static layer
  // resolution so that no cell the robot's centre crosses is skipped.
  const double r = options_.turning_radius;
  const double ds = 0.5 * grid_.frame().resolution;
  const int n = std::max(1, static_cast<int>(std::ceil(options_.step / ds)));
  for (int kind : {0, 1, -1}) {
    std::vector<Sample> samples;
    for (int i = 1; i <= n; ++i) {
      const double s = options_.step * i / n;
      if (kind == 0) {
        samples.push_back(Sample{s, 0.0, 0.0});
      } else {
        const double a = s / r;
        samples.push_back(Sample{r * std::sin(a), kind * r * (1.0 - std::cos(a)), kind * a});
      }
    }
    primitive_turn_.push_back(kind * options_.step / r);
    primitives_.push_back(std::move(samples));
  }
  state_cols_ = static_cast<int>(
      std::ceil(grid_.frame().width * grid_.frame().resolution / options_.cell_size));
  state_rows_ = static_cast<int>(
      std::ceil(grid_.frame().height * grid_.frame().resolution / options_.cell_size));
  best_.reserve(1 << 20);
}

bool HybridAStarPlanner::pose_free(double x, double y) const {
  const double fc = std::floor((x - grid_.frame().origin.x) / grid_.frame().resolution);
  const double fr = std::floor((y - grid_.frame().origin.y) / grid_.frame().resolution);
  if (!(fc >= 0 && fr >= 0 && fc < grid_.frame().width && fr < grid_.frame().height)) return false;
  return grid_.at(static_cast<int>(fc), static_cast<int>(fr)) == StaticCell::kFree;
}

double HybridAStarPlanner::deviation_at(double x, double y) const {
  return std::min(field_->at(Point2{x, y}), options_.deviation_band);
}

std::uint64_t HybridAStarPlanner::state_key(double x, double y, double theta) const {
  const auto c = static_cast<std::uint64_t>(std::clamp(
      static_cast<int>((x - grid_.frame().origin.x) / options_.cell_size), 0, state_cols_ - 1));
  const auto r = static_cast<std::uint64_t>(std::clamp(
      static_cast<int>((y - grid_.frame().origin.y) / options_.cell_size), 0, state_rows_ - 1));
  const int bins = options_.heading_bins;
  int b = static_cast<int>(std::floor(wrap_2pi(theta) / (2.0 * M_PI) * bins + 0.5)) % bins;
  return (static_cast<std::uint64_t>(b) * state_rows_ + r) * state_cols_ + c;
}

double HybridAStarPlanner::heuristic(double x, double y, double theta, const Pose2& goal) const {
  const std::int64_t cell = heuristic_search_.cell_of(Point2{x, y});
  const double grid = cell >= 0 ? heuristic_search_.cost(cell) : kInf;
  const double dubins = dubins_shortest(Pose2{x, y, theta}, goal, options_.turning_radius).length();
  return std::max(grid, dubins);
}

double HybridAStarPlanner::check_poses(const std::vector<Pose2>& poses) const {
  double dev = 0.0;
  double prev_d = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!pose_free(poses[i].x, poses[i].y)) return -1.0;
    const double d = deviation_at(poses[i].x, poses[i].y);
    if (i > 0) {
      const double len = std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
      dev += 0.5 * (d + prev_d) * len;
    }
    prev_d = d;
  }
  return dev;
}

PlanOutput HybridAStarPlanner::plan(const Pose2& start, const Pose2& goal) {
  PlanOutput out;
  const auto t0 = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  if (!pose_free(start.x, start.y)) {
    out.status = Status::kInvalidStart;
    return out;
  }
  if (!pose_free(goal.x, goal.y)) {
    out.status = Status::kInvalidGoal;
    return out;
  }
  // The obstacle heuristic: grid distances to the goal (symmetric moves, so a search
  // from the goal is the distance to it).
  heuristic_search_.run(heuristic_search_.cell_of(Point2{goal.x, goal.y}), -1);
  heuristic_s_ = elapsed();
  if (heuristic_s_ > options_.time_limit) {
    out.status = Status::kTimeout;
    return out;
  }
  if (!(heuristic_search_.cost(heuristic_search_.cell_of(Point2{start.x, start.y})) < kInf)) {
    out.status = Status::kNoPath;
    return out;
  }

  nodes_.clear();
  open_.clear();
  best_.clear();
  nodes_.push_back(Node{start.x, start.y, start.theta, 0.0, -1, -1, false});
  best_[state_key(start.x, start.y, start.theta)] = 0;
  open_.push_back(Entry{heuristic(start.x, start.y, start.theta, goal), 0});

  std::int64_t iterations = 0;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), entry_after);
    const std::int32_t id = open_.back().node;
    open_.pop_back();
    if (nodes_[id].closed) continue;
    const Node node = nodes_[id];
    const std::uint64_t key = state_key(node.x, node.y, node.theta);
    auto it = best_.find(key);
    if (it != best_.end() && it->second != id && nodes_[it->second].closed) continue;
    nodes_[id].closed = true;
    if (it != best_.end()) it->second = id;

    if (iterations >= options_.max_iterations ||
        ((iterations & 255) == 255 && elapsed() > options_.time_limit)) {
      out.status = Status::kTimeout;
      return out;
    }
    ++iterations;
    out.expanded = static_cast<std::size_t>(iterations);

    if (reach_goal(id, goal, out)) return out;

    expand(id, goal);
  }
  out.status = Status::kNoPath;
  return out;
}

bool HybridAStarPlanner::reach_goal(std::int32_t id, const Pose2& goal, PlanOutput& out) const {
  const Node& node = nodes_[id];
  const double to_goal = std::hypot(goal.x - node.x, goal.y - node.y);
  if (to_goal > options_.shot_distance) return false;
  const Pose2 here{node.x, node.y, node.theta};
  const DubinsPath shot = dubins_shortest(here, goal, options_.turning_radius);
  const std::vector<Pose2> shot_poses = shot.sample(0.5 * grid_.frame().resolution);
  if (check_poses(shot_poses) >= 0.0) {
    build_path(id, shot_poses, out);
    return true;
  }
  if (to_goal <= options_.goal_tolerance &&
      map_->segment_free(Point2{node.x, node.y}, Point2{goal.x, goal.y})) {
    build_path(id, {here, goal}, out);
    return true;
  }
  return false;
}

void HybridAStarPlanner::expand(std::int32_t id, const Pose2& goal) {
  const Node node = nodes_[id];
  const double c_g = options_.c_g;
  const double c = std::cos(node.theta);
  const double s = std::sin(node.theta);
  for (std::size_t k = 0; k < primitives_.size(); ++k) {
    double dev = 0.0;
    double prev_d = deviation_at(node.x, node.y);
    double px = node.x, py = node.y;
    bool ok = true;
    double x = 0.0, y = 0.0;
    for (const Sample& smp : primitives_[k]) {
      x = node.x + c * smp.dx - s * smp.dy;
      y = node.y + s * smp.dx + c * smp.dy;
      if (!pose_free(x, y)) {
        ok = false;
        break;
      }
      const double d = deviation_at(x, y);
      dev += 0.5 * (d + prev_d) * std::hypot(x - px, y - py);
      prev_d = d;
      px = x;
      py = y;
    }
    if (!ok) continue;
    const double theta = node.theta + primitive_turn_[k];
    const double g = node.g + options_.step + c_g * dev;
    const std::uint64_t nkey = state_key(x, y, theta);
    auto [slot, inserted] = best_.try_emplace(nkey, static_cast<std::int32_t>(nodes_.size()));
    if (!inserted) {
      const Node& other = nodes_[slot->second];
      if (other.closed || other.g <= g) continue;
      slot->second = static_cast<std::int32_t>(nodes_.size());
    }
    const double h = heuristic(x, y, theta, goal);
    if (!(h < kInf)) continue;
    nodes_.push_back(Node{x, y, theta, g, id, static_cast<std::int8_t>(k), false});
    open_.push_back(Entry{g + h, static_cast<std::int32_t>(nodes_.size() - 1)});
    std::push_heap(open_.begin(), open_.end(), entry_after);
  }
}

void HybridAStarPlanner::build_path(std::int32_t last, const std::vector<Pose2>& tail,
                                    PlanOutput& out) const {
  std::vector<std::int32_t> chain;
  for (std::int32_t i = last; i >= 0; i = nodes_[i].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  // Each primitive again, at <= 0.1 m, with the exact tangent heading.
  const double r = options_.turning_radius;
  const int pieces = std::max(1, static_cast<int>(std::ceil(options_.step / 0.1 - 1e-9)));
  Path path;
  path.reserve(chain.size() * pieces + tail.size() + 1);
  for (std::size_t j = 0; j < chain.size(); ++j) {
    const Node& n = nodes_[chain[j]];
    if (j + 1 < chain.size()) {
      const Node& next = nodes_[chain[j + 1]];
      const int kind = next.primitive == 0 ? 0 : (next.primitive == 1 ? 1 : -1);
      const double c = std::cos(n.theta);
      const double s = std::sin(n.theta);
      for (int i = 0; i < pieces; ++i) {
        const double len = options_.step * i / pieces;
        double dx = len, dy = 0.0, dth = 0.0;
        if (kind != 0) {
          const double a = len / r;
          dx = r * std::sin(a);
          dy = kind * r * (1.0 - std::cos(a));
          dth = kind * a;
        }
        path.push_back(
            PathPoint{n.x + c * dx - s * dy, n.y + s * dx + c * dy, n.theta + dth, kNoLane});
      }
    }
  }
  // The tail (Dubins shot or the last straight) starts at the last node's pose.
  for (std::size_t i = 0; i < tail.size(); ++i) {
    if (i + 1 < tail.size() || tail.size() == 1) {
      path.push_back(PathPoint{tail[i].x, tail[i].y, tail[i].theta, kNoLane});
    }
  }
  // The goal exactly, heading of the last piece of travel.
  const Pose2& end = tail.back();
  double theta = end.theta;
  if (!path.empty()) {
    const PathPoint& p = path.back();
    if (std::hypot(end.x - p.x, end.y - p.y) > 1e-9) theta = std::atan2(end.y - p.y, end.x - p.x);
  }
  path.push_back(PathPoint{end.x, end.y, theta, kNoLane});
  // Thin to <= 0.1 m (the shot is sampled finer for the collision check): a point is
  // dropped only when the next one is still within 0.1 m of the last kept point, so
  // every kept point is a checked sample. Headings wrapped to (-pi, pi].
  Path thin;
  thin.reserve(path.size());
  double since = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const bool is_last = i + 1 == path.size();
    const double next =
        is_last ? 0.0 : std::hypot(path[i + 1].x - path[i].x, path[i + 1].y - path[i].y);
    if (i == 0 || is_last || since + next > 0.1 + 1e-9) {
      PathPoint p = path[i];
      p.theta = std::atan2(std::sin(p.theta), std::cos(p.theta));
      thin.push_back(p);
      since = next;
    } else {
      since += next;
    }
  }
  out.path = std::move(thin);
  out.status = Status::kOk;
}

}  // namespace laneplan::baselines
