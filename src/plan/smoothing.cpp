#include "plan/smoothing.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/geometry.hpp"

namespace laneplan::detail {
namespace {

using Points = std::vector<Point2>;
using Flags = std::vector<char>;

constexpr double kMinSegment = 1e-9;  // shorter segments have no direction
constexpr double kSlack = 1e-12;      // rounding allowance of the limit checks
constexpr int kMaxRounds = 8;
// A point whose heading fails is first pulled harder towards raw (for
// kStiffRounds rounds), then pinned: pinning the lane points next to a cut's
// corner at once keeps the corner sharp, while a stiffer pull moves the turn
// onto the cut, where no heading limit applies.
constexpr int kStiffRounds = 3;
constexpr double kStiffer = 30.0;
// Why a point is marked: pin it at once, or stiffen it first.
constexpr char kPin = 1;
constexpr char kSteer = 2;

/// |a - b| without std::hypot's care for overflow, which costs most of the time here.
double dist(Point2 a, Point2 b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

/// Turning angle at b between ab and bc, in [0, pi].
double turn(Point2 a, Point2 b, Point2 c) {
  const Point2 u = b - a, v = c - b;
  const double cross = std::abs(u.x * v.y - u.y * v.x), dot = u.x * v.x + u.y * v.y;
  // Along a lane nearly every turn is (almost) zero: two terms of atan's series
  // are exact to 1e-16 there and skip the atan2 that every result would pay.
  if (dot > 0 && cross <= 1e-3 * dot) {
    const double t = cross / dot;
    return t - t * t * t / 3;
  }
  return std::atan2(cross, dot);
}

/// Curvature at every point; -1 where it is not defined (ends, short segments).
std::vector<double> curvatures(const Points& x) {
  std::vector<double> k(x.size(), -1.0);
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const double l1 = dist(x[i - 1], x[i]), l2 = dist(x[i], x[i + 1]);
    if (l1 > kMinSegment && l2 > kMinSegment)
      k[i] = turn(x[i - 1], x[i], x[i + 1]) / (0.5 * (l1 + l2));
  }
  return k;
}

PathCurvature summary(const Points& x) {
  PathCurvature c;
  double sum2 = 0;
  std::size_t counted = 0;
  for (const double k : curvatures(x)) {
    if (k < 0) continue;
    c.max = std::max(c.max, k);
    sum2 += k * k;
    ++counted;
  }
  if (counted > 0) c.rms = std::sqrt(sum2 / static_cast<double>(counted));
  return c;
}

/// Direction of travel at every point, not normalised: to the next point, the
/// last one from the previous; across a zero-length segment the one it arrived in.
Points directions(const Points& x, double first) {
  Points d(x.size(), Point2{std::cos(first), std::sin(first)});
  for (std::size_t i = 0; i < x.size() && x.size() >= 2; ++i) {
    const std::size_t a = i + 1 < x.size() ? i : i - 1;
    if (i > 0) d[i] = d[i - 1];
    if (dist(x[a], x[a + 1]) > kMinSegment) d[i] = x[a + 1] - x[a];
  }
  return d;
}

std::vector<double> headings(const Points& x, double first) {
  std::vector<double> h;
  h.reserve(x.size());
  for (const Point2 d : directions(x, first)) h.push_back(std::atan2(d.y, d.x));
  return h;
}

/// True when the angle between u and v is at most `limit`. Most angles here are
/// tiny, and angle <= tan(angle) settles them without atan2.
bool within(Point2 u, Point2 v, double limit) {
  const double c = u.x * v.x + u.y * v.y, s = std::abs(u.x * v.y - u.y * v.x);
  return (c > 0 && s <= limit * c) || std::atan2(s, c) <= limit;
}

double length_of(const Points& x) {
  double l = 0;
  for (std::size_t i = 1; i < x.size(); ++i) l += dist(x[i - 1], x[i]);
  return l;
}

Points positions(const Path& p) {
  Points x;
  x.reserve(p.size());
  for (const PathPoint& q : p) x.push_back({q.x, q.y});
  return x;
}

/// min sum |x[i-1] - 2 x[i] + x[i+1]|^2 + sum w[i] |x[i] - r[i]|^2, pinned points
/// at r: a pentadiagonal system whose pattern never changes, so it is analysed
/// once and factorised in O(n) each round; x and y share the factor. Natural
/// order and the upper triangle let Eigen factorise the matrix without a copy.
class Solver {
 public:
  explicit Solver(const Points& r) : r_(r), n_(static_cast<Eigen::Index>(r.size())) {
    for (std::size_t k = 1; k + 1 < r.size(); ++k) {  // D^T D by its bands
      d0_[k - 1] += 1;
      d0_[k] += 4;
      d0_[k + 1] += 1;
      d1_[k - 1] -= 2;  // (k - 1, k) and (k, k + 1)
      d1_[k] -= 2;
      d2_[k - 1] += 1;  // (k - 1, k + 1)
    }
    m_.resize(n_, n_);
    m_.reserve(3 * n_);
    for (Eigen::Index j = 0; j < n_; ++j) {  // column j: rows j - 2 .. j
      m_.startVec(j);
      for (Eigen::Index i = std::max<Eigen::Index>(0, j - 2); i <= j; ++i) m_.insertBack(i, j) = 1;
    }
    m_.finalize();
    ldlt_.analyzePattern(m_);
  }

  /// Empty when the factorisation fails.
  Points solve(const Flags& pinned, const std::vector<double>& w) {
    Eigen::MatrixX2d rhs(n_, 2);
    double* v = m_.valuePtr();  // column by column, rows in order
    for (Eigen::Index j = 0; j < n_; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const bool pin = pinned[u] != 0;
      if (j >= 2) *v++ = pin || pinned[u - 2] ? 0.0 : d2_[u - 2];
      if (j >= 1) *v++ = pin || pinned[u - 1] ? 0.0 : d1_[u - 1];
      *v++ = pin ? 1.0 : d0_[u] + w[u];
      const Point2 b = pin ? r_[u] : rhs_of(u, pinned, w[u]);
      rhs(j, 0) = b.x;
      rhs(j, 1) = b.y;
    }
    ldlt_.factorize(m_);
    if (ldlt_.info() != Eigen::Success) return {};
    const Eigen::MatrixX2d s = ldlt_.solve(rhs);
    Points x(r_.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      x[i] = pinned[i] != 0 ? r_[i] : Point2{s(e, 0), s(e, 1)};
    }
    return x;
  }

 private:
  /// w r[i], less the couplings to pinned neighbours (known values).
  Point2 rhs_of(std::size_t i, const Flags& pinned, double w) const {
    Point2 b = w * r_[i];
    const auto known = [&](std::size_t j, double a) {
      if (j < r_.size() && pinned[j] != 0) b = b - a * r_[j];
    };
    known(i + 1, d1_[i]);
    known(i + 2, d2_[i]);
    if (i >= 1) known(i - 1, d1_[i - 1]);
    if (i >= 2) known(i - 2, d2_[i - 2]);
    return b;
  }

  const Points& r_;
  Eigen::Index n_;
  std::vector<double> d0_ = std::vector<double>(r_.size()), d1_ = d0_, d2_ = d0_;
  Eigen::SparseMatrix<double> m_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>
      ldlt_;
};

/// Everything the limits compare against, computed once from the raw leg.
struct Limits {
  const Map& map;
  const Path& raw;
  const PlannerOptions& o;
  const SegmentTest& free;
  Points r;
  LegJoints joints;
  Points lane_dir;              ///< unit heading of the raw point's lane
  std::vector<double> allowed;  ///< heading limit at the point; < 0: none
  double raw_length = 0;
  double raw_max_curvature = 0;
};

/// Moves points back towards r until within max_offset of it (so of the raw
/// polyline), and non-finite ones onto r.
void clamp_offsets(const Limits& l, Points& x) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = dist(x[i], l.r[i]);
    if (!std::isfinite(d)) {
      x[i] = l.r[i];
    } else if (d > l.o.smooth_max_offset) {  // a hair inside, so rounding stays within
      x[i] = lerp(l.r[i], x[i], l.o.smooth_max_offset / d * (1 - 1e-12));
    }
  }
}

/// The heading limit of every point on a lane: the option's, or the raw point's
/// own error where the raw leg already exceeds it (a connection gap), so the raw
/// leg always passes.
void heading_limits(Limits& l) {
  const std::size_t n = l.r.size();
  const std::vector<double> raw = headings(l.r, l.raw.front().theta);
  l.lane_dir.assign(n, Point2{1, 0});
  l.allowed.assign(n, -1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const LaneIndex lane = l.raw[i].lane;
    if (lane < 0 || static_cast<std::size_t>(lane) >= l.map.lane_count()) continue;
    const double want = l.map.lane(lane).heading;
    l.lane_dir[i] = {std::cos(want), std::sin(want)};
    l.allowed[i] = std::max(l.o.smooth_max_heading, angle_between(raw[i], want)) + kSlack;
  }
}

/// Marks points first..last (inclusive) with `why`.
void mark(Flags& f, std::size_t first, std::size_t last, char why) {
  for (std::size_t i = first; i <= last; ++i) f[i] = static_cast<char>(f[i] | why);
}

/// The points each failing limit depends on. A segment equal to a raw one is
/// taken as free (the raw leg meets every limit).
Flags violations(const Limits& l, const Points& x) {
  const std::size_t n = x.size();
  Flags bad(n, 0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const bool moved = x[i] != l.r[i] || x[i + 1] != l.r[i + 1];
    if (moved && !l.free(x[i], x[i + 1])) mark(bad, i, i + 1, kPin);
  }
  const Points d = directions(x, l.raw.front().theta);
  for (std::size_t i = 0; i < n; ++i) {
    if (l.allowed[i] < 0 || within(d[i], l.lane_dir[i], l.allowed[i])) continue;
    mark(bad, i + 1 < n ? i : i - 1, i + 1 < n ? i + 1 : i, kSteer);
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {  // half the slack: curvature_of divides again
    const double l1 = dist(x[i - 1], x[i]), l2 = dist(x[i], x[i + 1]);
    const double limit = (l.raw_max_curvature + 0.5 * kSlack) * 0.5 * (l1 + l2);
    if (l1 > kMinSegment && l2 > kMinSegment && !within(x[i] - x[i - 1], x[i + 1] - x[i], limit))
      mark(bad, i - 1, i + 1, kPin);
  }
  if (length_of(x) > 1.01 * l.raw_length) {  // rare: pin where segments grew
    for (std::size_t i = 0; i + 1 < n; ++i)
      if (dist(x[i], x[i + 1]) > dist(l.r[i], l.r[i + 1])) mark(bad, i, i + 1, kPin);
  }
  return bad;
}

bool any(const Flags& f) {
  return std::any_of(f.begin(), f.end(), [](char c) { return c != 0; });
}

/// Solves round after round, pinning or stiffening the offenders; empty when
/// limits still fail after the last resort.
Points smooth_points(const Limits& l) {
  const std::size_t n = l.r.size();
  Flags pinned(n, 0), bad;
  // The ends, and their neighbours at a joint with another leg: the turn there
  // spans both legs, so it stays the raw one (the whole path's max curvature
  // stays within the raw one's too).
  pinned[0] = pinned[n - 1] = 1;
  if (l.joints.before) pinned[1] = 1;
  if (l.joints.after) pinned[n - 2] = 1;
  for (std::size_t i = 0; i + 1 < n; ++i)  // a duplicate point stays a duplicate
    if (dist(l.r[i], l.r[i + 1]) <= kMinSegment) pinned[i] = pinned[i + 1] = 1;
  std::vector<double> w(n, l.o.smooth_pull);
  Solver solver(l.r);
  Points x;
  for (int round = 0; round < kMaxRounds; ++round) {
    x = solver.solve(pinned, w);
    if (x.empty()) return {};
    clamp_offsets(l, x);
    bad = violations(l, x);
    if (!any(bad)) return x;
    for (std::size_t i = 0; i < n; ++i) {
      if ((bad[i] & kPin) != 0 || (bad[i] != 0 && round >= kStiffRounds)) pinned[i] = 1;
      if (bad[i] != 0) w[i] *= kStiffer;
    }
  }
  // Last resort: the raw points where limits still fail and next to them.
  for (std::size_t i = 0; i < n; ++i)
    if (bad[i] != 0 || (i > 0 && bad[i - 1] != 0) || (i + 1 < n && bad[i + 1] != 0)) x[i] = l.r[i];
  return any(violations(l, x)) ? Points{} : x;
}

bool usable(const Path& raw, const PlannerOptions& o) {
  const bool finite = std::all_of(raw.begin(), raw.end(), [](const PathPoint& q) {
    return std::isfinite(q.x) && std::isfinite(q.y);
  });
  return finite && raw.size() >= 3 && o.smooth_pull > 0 && o.smooth_max_offset > 0 &&
         o.smooth_max_heading >= 0;
}

}  // namespace

PathCurvature curvature_of(const Path& path) {
  // summary(curvatures(...)) in one pass without copies: every result pays it.
  PathCurvature c;
  double sum2 = 0;
  std::size_t counted = 0;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const Point2 a{path[i - 1].x, path[i - 1].y}, b{path[i].x, path[i].y},
        d{path[i + 1].x, path[i + 1].y};
    const Point2 u = b - a, v = d - b;
    const double q1 = u.x * u.x + u.y * u.y, q2 = v.x * v.x + v.y * v.y;
    if (!(q1 > kMinSegment * kMinSegment && q2 > kMinSegment * kMinSegment)) continue;
    ++counted;
    // Straight on (most points along a lane): below 1e-12 rad the curvature is
    // under 1e-9 1/m, counted as 0 without the square roots.
    const double cross = std::abs(u.x * v.y - u.y * v.x), dot = u.x * v.x + u.y * v.y;
    if (dot > 0 && cross <= 1e-12 * dot) continue;
    const double k = turn(a, b, d) / (0.5 * (std::sqrt(q1) + std::sqrt(q2)));
    c.max = std::max(c.max, k);
    sum2 += k * k;
  }
  if (counted > 0) c.rms = std::sqrt(sum2 / static_cast<double>(counted));
  return c;
}

Path smooth_leg(const Map& map, const Path& raw, const PlannerOptions& o, const SegmentTest& free,
                LegJoints joints) {
  if (!usable(raw, o) || !free) return raw;
  Limits l{map, raw, o, free, positions(raw), joints, {}, {}, 0, 0};
  heading_limits(l);
  l.raw_length = length_of(l.r);
  l.raw_max_curvature = summary(l.r).max;
  const Points x = smooth_points(l);
  if (x.empty()) return raw;
  const std::vector<double> h = headings(x, raw.front().theta);
  Path out(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) out[i] = {x[i].x, x[i].y, h[i], raw[i].lane};
  return out;
}

}  // namespace laneplan::detail
