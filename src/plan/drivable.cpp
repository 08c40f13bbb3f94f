#include "plan/drivable.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <queue>
#include <string>

#include "core/geometry.hpp"
#include "core/tolerance.hpp"
#include "plan/dubins.hpp"

namespace laneplan::detail {
namespace {

constexpr double kNoLength = 1e-9;  // shorter segments have no direction
// Output points closer than this (and not on each other) are merged: the
// direction of so short a segment would be rounding (Out::push).
constexpr double kMerge = 1e-6;
// What a kept raw corner or a turn in place costs in the chain, metres: any
// curve that fits is cheaper, and the fewest such places are kept.
constexpr double kPenalty = 1e6;
// Poses on each straight of the simplified path, at these multiples of the
// radius from either end: room for a curve to begin and end.
constexpr double kOffsets[] = {0.5, 1.0, 2.0, 4.0};
// Metres of cost per square metre a curve sweeps off the skeleton: a curve
// that hugs the planned path (its lanes) is preferred to a shorter one that
// cuts across, so a turn stays where the network turns.
constexpr double kStray = 1.0;
// A via-point is passed with one of these headings, or its own in and out ones.
constexpr int kViaHeadings = 16;

/// The planned path without repeated points, its arclength and joints.
struct Polyline {
  std::vector<Point2> x;
  std::vector<LaneIndex> lane;
  std::vector<double> s;
  std::vector<std::size_t> joints;
};

Polyline compact(const Path& raw, const std::vector<std::size_t>& joints) {
  Polyline p;
  std::vector<std::size_t> at(raw.size(), 0);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const Point2 q{raw[i].x, raw[i].y};
    if (p.x.empty() || distance(q, p.x.back()) > kNoLength) {
      p.s.push_back(p.x.empty() ? 0.0 : p.s.back() + distance(q, p.x.back()));
      p.x.push_back(q);
      p.lane.push_back(raw[i].lane);
    }
    at[i] = p.x.size() - 1;
  }
  for (const std::size_t j : joints) p.joints.push_back(at[std::min(j, raw.size() - 1)]);
  return p;
}

/// Douglas-Peucker within eps, every kept chord free: the corners of the path.
std::vector<std::size_t> corners(const Polyline& p, double eps, const SegmentTest& free) {
  std::vector<std::size_t> keep{0, p.x.size() - 1};
  keep.insert(keep.end(), p.joints.begin(), p.joints.end());
  std::sort(keep.begin(), keep.end());
  keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
  std::vector<char> mark(p.x.size(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> todo;
  for (std::size_t k = 0; k + 1 < keep.size(); ++k) todo.emplace_back(keep[k], keep[k + 1]);
  for (const std::size_t k : keep) mark[k] = 1;
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    if (b <= a + 1) continue;
    std::size_t far = a + 1;
    double worst = -1;
    for (std::size_t k = a + 1; k < b; ++k) {
      const double d = point_segment_distance2(p.x[k], p.x[a], p.x[b]);
      if (d > worst) worst = d, far = k;
    }
    if (worst <= eps * eps && free(p.x[a], p.x[b])) continue;
    mark[far] = 1;
    todo.emplace_back(a, far);
    todo.emplace_back(far, b);
  }
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < mark.size(); ++k)
    if (mark[k] != 0) out.push_back(k);
  return out;
}

/// The simplified path: vertices, directions and arclength of its straights.
struct Skeleton {
  std::vector<Point2> v;
  std::vector<std::size_t> raw;  ///< the vertex's index in the Polyline
  std::vector<double> dir;       ///< of straight k (v[k] to v[k+1])
  std::vector<double> at;        ///< arclength of v[k] along the skeleton
  std::vector<char> joint;       ///< v[k] is a via-point
};

Skeleton skeleton_of(const Polyline& p, const std::vector<std::size_t>& idx) {
  Skeleton k;
  for (const std::size_t i : idx) {
    k.at.push_back(k.v.empty() ? 0.0 : k.at.back() + distance(k.v.back(), p.x[i]));
    k.v.push_back(p.x[i]);
    k.raw.push_back(i);
    k.joint.push_back(std::find(p.joints.begin(), p.joints.end(), i) != p.joints.end() ? 1 : 0);
  }
  for (std::size_t i = 0; i + 1 < k.v.size(); ++i) {
    const Point2 d = k.v[i + 1] - k.v[i];
    k.dir.push_back(std::atan2(d.y, d.x));
  }
  return k;
}

/// A pose the line may pass: on a straight, or at a vertex (start, via, goal).
struct Node {
  Point2 p;
  double in = 0, out = 0;  ///< heading arriving and leaving (differ: a turn in place)
  int before = -1;         ///< the straight it arrives along (-1: none, the start)
  int after = -1;          ///< the straight it leaves along (-1: none, the goal)
  double at = 0;           ///< arclength along the skeleton
  int band = 0;            ///< even: a vertex's group; odd: the straights between
  bool raw_ok = false;     ///< in and out are the skeleton's: raw pieces may join it
  double penalty = 0;
  std::string warning;
};

std::string warning_text(const char* f, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

struct Builder {
  const Skeleton& k;
  const DrivableQuery& q;
  std::vector<Node> nodes;

  void add(Node n) { nodes.push_back(std::move(n)); }

  /// The nodes at vertex i: a given heading (and the turn in place to the
  /// skeleton's when no curve meets it), or the skeleton's own directions.
  void vertex(std::size_t i, int band, const std::string& name) {
    const std::size_t last = k.v.size() - 1;
    Node n;
    n.p = k.v[i];
    n.before = i == 0 ? -1 : static_cast<int>(i) - 1;
    n.after = i == last ? -1 : static_cast<int>(i);
    n.at = k.at[i];
    n.band = band;
    const double in = i == 0 ? k.dir[0] : k.dir[i - 1];
    const double out = i == last ? k.dir[i - 1] : k.dir[i];
    const bool fixed = (i == 0 && q.start_heading) || (i == last && q.goal_heading);
    const bool via = i != 0 && i != last;
    if (fixed || via) {
      std::vector<double> hs;
      if (fixed) hs.push_back(i == 0 ? q.start.theta : q.goal.theta);
      if (via) {
        hs = {in, out, in + 0.5 * signed_turn(in, out)};
        for (int h = 0; h < kViaHeadings; ++h) hs.push_back(2 * kPi * h / kViaHeadings);
      }
      for (const double h : hs) {
        Node s = n;
        s.in = s.out = h;
        add(s);
      }
    }
    // The skeleton's own directions: the start's or goal's given heading reached
    // by a turn in place, or a via-point's corner kept.
    Node r = n;
    r.in = fixed && i == 0 ? q.start.theta : in;
    r.out = fixed && i == last ? q.goal.theta : out;
    r.raw_ok = true;
    const double t = signed_turn(r.in, r.out);
    if ((fixed || via) && std::abs(t) > kAngleTolerance) {
      r.penalty = kPenalty;
      r.warning = name + warning_text(
                             ": no free curve of radius %.3g m meets the heading here; the "
                             "robot turns in place by %.4f rad",
                             q.radius, t);
    }
    add(r);
  }

  /// Poses along straight i, off its ends.
  void straight(std::size_t i, int band) {
    const double len = k.at[i + 1] - k.at[i];
    std::vector<double> offs;
    for (const double c : kOffsets) {
      const double e = std::min(c * q.radius, 0.5 * len);
      offs.push_back(e);
      offs.push_back(len - e);
    }
    std::sort(offs.begin(), offs.end());
    offs.erase(std::unique(offs.begin(), offs.end(),
                           [](double a, double b) { return std::abs(a - b) <= kMerge; }),
               offs.end());
    for (const double e : offs) {
      if (e <= kMerge || e >= len - kMerge) continue;
      Node n;
      n.p = lerp(k.v[i], k.v[i + 1], e / len);
      n.in = n.out = k.dir[i];
      n.before = n.after = static_cast<int>(i);
      n.at = k.at[i] + e;
      n.band = band;
      n.raw_ok = true;
      add(n);
    }
  }

  void build() {
    int band = 0, via = 0;
    for (std::size_t i = 0; i < k.v.size(); ++i) {
      const bool end = i == 0 || i + 1 == k.v.size();
      if (end || k.joint[i] != 0) {
        const std::string name =
            i == 0 ? "start" : (i + 1 == k.v.size() ? "goal" : "via " + std::to_string(via++));
        if (i > 0) ++band;  // from the straights' band to this vertex's
        vertex(i, band, name);
        ++band;
      }
      if (i + 1 < k.v.size()) straight(i, band);
    }
  }
};

enum class Kind { kStraight, kRaw, kCurve };

/// How the chain reaches a node.
struct Step {
  int from = -1;
  Kind kind = Kind::kStraight;
  DubinsPath curve;
};

struct Chain {
  const Skeleton& k;
  const DrivableQuery& q;
  const std::vector<Node>& n;
  double window = 0;  ///< longest curve considered, metres of skeleton
  double reach = 0;   ///< how far a curve may leave the skeleton
  double step = 0;    ///< sample distance along curves
  std::vector<int> next_raw;
  std::vector<std::vector<int>> prev_raw;     ///< the nodes whose next_raw is this one
  std::vector<std::vector<int>> on_straight;  ///< the nodes leaving along each straight
  std::vector<int> seen;                      ///< predecessors(): the last j that took it
  std::vector<double> best;
  std::vector<Step> how;

  bool allowed(int i, int j) const {
    const int bi = n[i].band, bj = n[j].band;
    return bi % 2 == 0 ? (bj == bi + 1 || bj == bi + 2) : (bj == bi || bj == bi + 1);
  }

  bool straight(int i, int j) const {
    const int s = n[i].after;
    return s >= 0 && s == n[j].before && angle_between(n[i].out, k.dir[s]) <= kAngleTolerance &&
           angle_between(n[j].in, k.dir[s]) <= kAngleTolerance;
  }

  /// Skeleton vertices strictly between nodes i and j that turn.
  int corners_between(int i, int j) const {
    int c = 0;
    for (int m = n[i].after + 1; m <= n[j].before; ++m)
      if (angle_between(k.dir[m - 1], k.dir[m]) > kAngleTolerance) ++c;
    return c;
  }

  double skeleton_distance(Point2 p, int lo, int hi) const {
    double d2 = kInf;
    for (int m = lo; m <= hi; ++m)
      d2 = std::min(d2, point_segment_distance2(p, k.v[m], k.v[m + 1]));
    return std::sqrt(d2);
  }

  /// What the curve costs: its length plus kStray times its integral of the
  /// distance from the skeleton; kInf when it leaves the straights it replaces
  /// by more than `reach`.
  double curve_cost(const std::vector<Pose2>& pts, double length, int i, int j) const {
    const int lo = n[i].before >= 0 ? n[i].before : n[i].after;
    const int hi = n[j].after >= 0 ? n[j].after : n[j].before;
    double stray = 0, last = 0;
    for (std::size_t m = 0; m < pts.size(); ++m) {
      const double off = skeleton_distance({pts[m].x, pts[m].y}, lo, hi);
      if (!at_most(off, reach)) return kInf;
      if (m > 0)
        stray += 0.5 * (off + last) * distance({pts[m - 1].x, pts[m - 1].y}, {pts[m].x, pts[m].y});
      last = off;
    }
    return length + kStray * stray;
  }

  /// The curve lies in passable areas and on free segments.
  bool clear(const std::vector<Pose2>& pts) const {
    for (const Pose2& p : pts)
      if (!q.passable({p.x, p.y})) return false;
    for (std::size_t m = 1; m < pts.size(); ++m)
      if (!q.free({pts[m - 1].x, pts[m - 1].y}, {pts[m].x, pts[m].y})) return false;
    return true;
  }

  /// How far a curve's key is known: a lower bound by the straight distance,
  /// by its length, or its whole cost.
  enum Known { kDistance, kLength, kCost, kCleared };

  struct Cand {
    double key;
    int from;  ///< the slot in reach_node's predecessors
    Kind kind;
    Known known;
    int word = -1;  ///< of the curve's words, once they are known
    bool operator>(const Cand& o) const { return key > o.key; }
  };

  /// The nodes that may lead into j: those within `window` behind it, those on
  /// its straight (however far) and those whose next raw piece ends at j.
  std::vector<int> predecessors(int j) {
    std::vector<int> out;
    const auto take = [&](int i) {
      if (i >= j || seen[i] == j || !allowed(i, j) || best[i] >= kInf) return;
      seen[i] = j;
      out.push_back(i);
    };
    for (int i = j - 1; i >= 0 && n[j].at - n[i].at <= window; --i) take(i);
    if (n[j].before >= 0)
      for (const int i : on_straight[static_cast<std::size_t>(n[j].before)]) take(i);
    for (const int i : prev_raw[static_cast<std::size_t>(j)]) take(i);
    return out;
  }

  /// The cheapest way into node j: candidates by a lower bound, curves computed
  /// and checked only when they come first.
  void reach_node(int j) {
    const std::vector<int> from = predecessors(j);
    std::priority_queue<Cand, std::vector<Cand>, std::greater<>> heap;
    for (std::size_t slot = 0; slot < from.size(); ++slot) {
      const int i = from[slot];
      const auto k_slot = static_cast<int>(slot);
      if (straight(i, j)) {
        heap.push({best[i] + n[j].at - n[i].at, k_slot, Kind::kStraight, kCost});
        continue;
      }
      if (next_raw[i] == j)
        heap.push({best[i] + n[j].at - n[i].at + kPenalty * corners_between(i, j), k_slot,
                   Kind::kRaw, kCost});
      if (n[j].at - n[i].at <= window)
        heap.push({best[i] + distance(n[i].p, n[j].p), k_slot, Kind::kCurve, kDistance});
    }
    std::vector<std::vector<DubinsPath>> words(from.size());
    while (!heap.empty()) {
      const Cand c = heap.top();
      heap.pop();
      const int i = from[static_cast<std::size_t>(c.from)];
      std::vector<DubinsPath>& w = words[static_cast<std::size_t>(c.from)];
      if (c.kind != Kind::kCurve || c.known == kCleared) {
        best[j] = c.key + n[j].penalty;
        how[j] = {i, c.kind, c.kind == Kind::kCurve ? w[c.word] : DubinsPath{}};
        return;
      }
      // Each stage costs more than the last, and runs only for the cheapest.
      if (c.known == kDistance) {
        w = dubins_words({n[i].p.x, n[i].p.y, n[i].out}, {n[j].p.x, n[j].p.y, n[j].in}, q.radius);
        for (std::size_t m = 0; m < w.size(); ++m)
          heap.push({best[i] + w[m].length, c.from, Kind::kCurve, kLength, static_cast<int>(m)});
        continue;
      }
      const DubinsPath& d = w[c.word];
      const std::vector<Pose2> pts = sample_dubins(d, step, q.spacing);
      const double more = c.known == kLength ? curve_cost(pts, d.length, i, j)
                                             : (clear(pts) ? c.key - best[i] : kInf);
      if (more < kInf)
        heap.push({best[i] + more, c.from, Kind::kCurve, Known(c.known + 1), c.word});
    }
  }

  void run() {
    const int count = static_cast<int>(n.size());
    next_raw.assign(n.size(), -1);
    prev_raw.assign(n.size(), {});
    on_straight.assign(k.dir.size(), {});
    seen.assign(n.size(), -1);
    for (int i = 0; i < count; ++i) {
      if (n[i].after >= 0) on_straight[static_cast<std::size_t>(n[i].after)].push_back(i);
      for (int j = i + 1; j < count && n[i].raw_ok; ++j)
        if (n[j].raw_ok && allowed(i, j)) {
          next_raw[i] = j;
          prev_raw[static_cast<std::size_t>(j)].push_back(i);
          break;
        }
    }
    best.assign(n.size(), kInf);
    how.assign(n.size(), Step{});
    for (int j = 0; j < count; ++j) {
      if (n[j].band == 0) {
        best[j] = n[j].penalty;
      } else {
        reach_node(j);
      }
    }
  }
};

/// Output points with their arclength on the skeleton (for their lanes).
struct Out {
  Path path;
  std::vector<double> at;
  bool last_is_node = false;

  /// A point within kMerge of the last one, but not on it, would leave a segment
  /// whose direction is rounding: an intermediate point is then left out, and a
  /// node's point (an edge's end) takes the place of an intermediate last one.
  /// A turn in place repeats its point exactly.
  void push(Point2 p, double theta, double s, bool node) {
    if (!path.empty()) {
      const double d = distance(p, last());
      if (d > 0 && d < kMerge && !node) return;
      if (d > 0 && d < kMerge && !last_is_node) {
        path.back() = {p.x, p.y, theta, kNoLane};
        at.back() = s;
        last_is_node = true;
        return;
      }
    }
    path.push_back({p.x, p.y, theta, kNoLane});
    at.push_back(s);
    last_is_node = node;
  }
  Point2 last() const { return {path.back().x, path.back().y}; }
};

/// Points after a up to b, at most `spacing` apart.
void emit_straight(Out& o, Point2 b, double at_b, double spacing) {
  const Point2 a = o.last();
  const double at_a = o.at.back(), len = distance(a, b);
  if (len <= kNoLength) return;
  const double th = std::atan2(b.y - a.y, b.x - a.x);
  const int steps = std::max(1, static_cast<int>(std::ceil(len / spacing - 1e-9)));
  for (int m = 1; m <= steps; ++m) {
    const double f = static_cast<double>(m) / steps;
    o.push(m == steps ? b : lerp(a, b, f), th, at_a + f * (at_b - at_a), m == steps);
  }
}

class Assembler {
 public:
  Assembler(const Skeleton& k, const DrivableQuery& q, const std::vector<Node>& n, const Chain& c)
      : k_(k), q_(q), n_(n), c_(c) {}

  DrivableLine line(int goal, const Polyline& p) {
    std::vector<int> chain;
    for (int j = goal; j >= 0; j = c_.how[j].from) chain.push_back(j);
    std::reverse(chain.begin(), chain.end());
    const Node& first = n_[chain.front()];
    o_.push(first.p, first.in, first.at, true);
    arrive(chain.front(), true);
    for (std::size_t m = 1; m < chain.size(); ++m) {
      edge(chain[m - 1], chain[m]);
      arrive(chain[m], m + 1 == chain.size());
    }
    label(p);
    line_.path = std::move(o_.path);
    return std::move(line_);
  }

 private:
  void arrive(int j, bool end) {
    const Node& v = n_[j];
    if (v.band % 2 == 0 && !end) line_.joints.push_back(o_.path.size() - 1);
    if (!v.warning.empty()) line_.warnings.push_back({v.p, v.warning});
    const double t = signed_turn(v.in, v.out);
    if (std::abs(t) > 0) {
      if (v.before < 0) line_.turn_in_place.start = t;
      if (v.after < 0) line_.turn_in_place.goal = t;
      o_.push(v.p, v.out, v.at, true);  // the turn in place: the same point, the new heading
    }
  }

  void edge(int i, int j) {
    const Step& s = c_.how[j];
    if (s.kind == Kind::kStraight) return emit_straight(o_, n_[j].p, n_[j].at, q_.spacing);
    if (s.kind == Kind::kRaw) return raw(i, j);
    const std::vector<Pose2> pts = sample_dubins(s.curve, c_.step, q_.spacing);
    const double a = n_[i].at, b = n_[j].at;
    double along = 0;
    for (std::size_t m = 1; m < pts.size(); ++m) {
      along += distance({pts[m - 1].x, pts[m - 1].y}, {pts[m].x, pts[m].y});
      const double f = s.curve.length > 0 ? std::min(1.0, along / s.curve.length) : 1.0;
      // The curve ends on the pose to rounding (dubins.cpp): the pose's own
      // point, so that a via-point is an output point exactly.
      const bool end = m + 1 == pts.size();
      o_.push(end ? n_[j].p : Point2{pts[m].x, pts[m].y}, end ? n_[j].in : pts[m].theta,
              a + f * (b - a), end);
    }
  }

  /// The skeleton from node i to node j, its corners kept.
  void raw(int i, int j) {
    for (int m = n_[i].after + 1; m <= n_[j].before; ++m) {
      emit_straight(o_, k_.v[m], k_.at[m], q_.spacing);
      if (angle_between(k_.dir[m - 1], k_.dir[m]) <= kAngleTolerance) continue;
      line_.warnings.push_back(
          {k_.v[m],
           warning_text("corner at (%.3f, %.3f): no free curve of the radius turns here; the raw "
                        "corner is kept (a turn in place)",
                        k_.v[m].x, k_.v[m].y)});
    }
    emit_straight(o_, n_[j].p, n_[j].at, q_.spacing);
  }

  /// Each point's lane: the raw point at the same share of its straight.
  void label(const Polyline& p) {
    for (std::size_t m = 0; m < o_.path.size(); ++m) {
      const double s = o_.at[m];
      const auto it = std::upper_bound(k_.at.begin(), k_.at.end(), s);
      const std::size_t v = std::min<std::size_t>(
          it == k_.at.begin() ? 0 : static_cast<std::size_t>(it - k_.at.begin()) - 1,
          k_.v.size() - 2);
      const double len = k_.at[v + 1] - k_.at[v];
      const double f = len > 0 ? std::clamp((s - k_.at[v]) / len, 0.0, 1.0) : 0.0;
      const double rs = p.s[k_.raw[v]] + f * (p.s[k_.raw[v + 1]] - p.s[k_.raw[v]]);
      const auto r = std::lower_bound(p.s.begin(), p.s.end(), rs);
      o_.path[m].lane = p.lane[std::min<std::size_t>(static_cast<std::size_t>(r - p.s.begin()),
                                                     p.lane.size() - 1)];
    }
  }

  const Skeleton& k_;
  const DrivableQuery& q_;
  const std::vector<Node>& n_;
  const Chain& c_;
  Out o_;
  DrivableLine line_;
};

}  // namespace

DrivableLine drivable_line(const Path& raw, const std::vector<std::size_t>& joints,
                           const DrivableQuery& q) {
  const Polyline p = compact(raw, joints);
  if (p.x.size() < 2 || !(q.radius > 0)) {
    DrivableLine same;
    same.path = raw;
    same.joints = joints;
    return same;
  }
  const double eps = std::min(0.1, q.radius / 3);
  const Skeleton k = skeleton_of(p, corners(p, eps, q.free));
  Builder b{k, q, {}};
  b.build();
  Chain c{k, q, b.nodes, 0, 0, 0, {}, {}, {}, {}, {}, {}};
  c.window = std::max(12 * q.radius, 3.0);
  c.reach = std::max(q.max_offset, 3 * q.radius) + eps;
  c.step = std::min(q.spacing, 0.2 * q.radius);
  c.run();
  int goal = -1;
  const int last_band = b.nodes.back().band;
  for (int j = 0; j < static_cast<int>(b.nodes.size()); ++j)
    if (b.nodes[j].band == last_band && (goal < 0 || c.best[j] < c.best[goal])) goal = j;
  if (goal < 0 || !(c.best[goal] < kInf)) {  // the raw chain always reaches it: a guard
    DrivableLine same;
    same.path = raw;
    same.joints = joints;
    same.warnings.push_back({p.x.back(), "no drivable line was built; the raw path is kept"});
    return same;
  }
  DrivableLine line = Assembler(k, q, b.nodes, c).line(goal, p);
  // The goal exactly (a last cut under 1e-9 m merged it into the point before).
  line.path.back().x = raw.back().x;
  line.path.back().y = raw.back().y;
  return line;
}

}  // namespace laneplan::detail
