#include "plan/dubins.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"

namespace laneplan::detail {
namespace {

/// A piece shorter than this (metres) gets no sample of its own (sample_dubins):
/// a segment so short would have a direction of rounding.
constexpr double kTinyPiece = 1e-6;

double mod2pi(double a) {
  const double m = std::fmod(a, 2 * kPi);
  return m < 0 ? m + 2 * kPi : m;
}

/// The pose after driving `length` metres of piece `p` from `a`.
Pose2 drive(const Pose2& a, const DubinsPiece& p, double length, double r) {
  if (p.turn == 0)
    return {a.x + length * std::cos(a.theta), a.y + length * std::sin(a.theta), a.theta};
  const auto k = static_cast<double>(p.turn);
  const double phi = k * length / r;  // signed turn
  const double th = a.theta + phi;
  return {a.x + k * r * (std::sin(th) - std::sin(a.theta)),
          a.y - k * r * (std::cos(th) - std::cos(a.theta)), th};
}

/// The normalised lengths (t, p, q) of one word in the frame where the goal lies
/// d radii along +x, the headings alpha and beta; none when the word does not exist.
struct Word {
  std::array<int, 3> turns;
  bool ok = false;
  std::array<double, 3> len{};
};

Word lsl(double d, double a, double b) {
  Word w{{1, 0, 1}};
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double p2 = 2 + d * d - 2 * std::cos(a - b) + 2 * d * (sa - sb);
  if (p2 < 0) return w;
  const double th = std::atan2(cb - ca, d + sa - sb);
  w.len = {mod2pi(th - a), std::sqrt(p2), mod2pi(b - th)};
  w.ok = true;
  return w;
}

Word rsr(double d, double a, double b) {
  Word w{{-1, 0, -1}};
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double p2 = 2 + d * d - 2 * std::cos(a - b) + 2 * d * (sb - sa);
  if (p2 < 0) return w;
  const double th = std::atan2(ca - cb, d - sa + sb);
  w.len = {mod2pi(a - th), std::sqrt(p2), mod2pi(th - b)};
  w.ok = true;
  return w;
}

Word lsr(double d, double a, double b) {
  Word w{{1, 0, -1}};
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double p2 = -2 + d * d + 2 * std::cos(a - b) + 2 * d * (sa + sb);
  if (p2 < 0) return w;
  const double p = std::sqrt(p2);
  const double th = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
  w.len = {mod2pi(th - a), p, mod2pi(th - b)};
  w.ok = true;
  return w;
}

Word rsl(double d, double a, double b) {
  Word w{{-1, 0, 1}};
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double p2 = d * d - 2 + 2 * std::cos(a - b) - 2 * d * (sa + sb);
  if (p2 < 0) return w;
  const double p = std::sqrt(p2);
  const double th = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
  w.len = {mod2pi(a - th), p, mod2pi(b - th)};
  w.ok = true;
  return w;
}

Word rlr(double d, double a, double b) {
  Word w{{-1, 1, -1}};
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double c = (6 - d * d + 2 * std::cos(a - b) + 2 * d * (sa - sb)) / 8;
  if (std::abs(c) > 1) return w;
  const double p = mod2pi(2 * kPi - std::acos(c));
  const double t = mod2pi(a - std::atan2(ca - cb, d - sa + sb) + p / 2);
  w.len = {t, p, mod2pi(a - b - t + p)};
  w.ok = true;
  return w;
}

Word lrl(double d, double a, double b) {
  Word w{{1, -1, 1}};
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double c = (6 - d * d + 2 * std::cos(a - b) + 2 * d * (sb - sa)) / 8;
  if (std::abs(c) > 1) return w;
  const double p = mod2pi(2 * kPi - std::acos(c));
  const double t = mod2pi(-a - std::atan2(ca - cb, d + sa - sb) + p / 2);
  w.len = {t, p, mod2pi(b - a - t + p)};
  w.ok = true;
  return w;
}

/// The word as metres from `from`; kept only when it ends on `to`.
std::optional<DubinsPath> realise(const Word& w, const Pose2& from, const Pose2& to, double r) {
  if (!w.ok) return std::nullopt;
  DubinsPath path{from, r, {}, 0.0};
  for (std::size_t i = 0; i < 3; ++i) {
    path.pieces[i] = {w.turns[i], w.len[i] * r};
    path.length += path.pieces[i].length;
  }
  const Pose2 end = dubins_at(path, path.length);
  // The closed forms are exact up to rounding: 1e-9 of the radius (and of the
  // path) leaves room for it and none for a wrong word.
  const double tol = 1e-9 * (r + path.length);
  if (std::hypot(end.x - to.x, end.y - to.y) > tol || angle_between(end.theta, to.theta) > 1e-9)
    return std::nullopt;
  return path;
}

}  // namespace

std::vector<DubinsPath> dubins_words(const Pose2& from, const Pose2& to, double r) {
  const bool finite = std::isfinite(from.x) && std::isfinite(from.y) && std::isfinite(from.theta) &&
                      std::isfinite(to.x) && std::isfinite(to.y) && std::isfinite(to.theta) &&
                      std::isfinite(r) && r > 0;
  std::vector<DubinsPath> out;
  if (!finite) return out;
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double d = std::hypot(dx, dy) / r;
  const double phi = d > 0 ? std::atan2(dy, dx) : 0.0;
  const double a = mod2pi(from.theta - phi), b = mod2pi(to.theta - phi);
  for (const Word& w :
       {lsl(d, a, b), rsr(d, a, b), lsr(d, a, b), rsl(d, a, b), rlr(d, a, b), lrl(d, a, b)}) {
    std::optional<DubinsPath> p = realise(w, from, to, r);
    if (p) out.push_back(*p);
  }
  std::sort(out.begin(), out.end(),
            [](const DubinsPath& x, const DubinsPath& y) { return x.length < y.length; });
  return out;
}

std::optional<DubinsPath> shortest_dubins(const Pose2& from, const Pose2& to, double r) {
  std::vector<DubinsPath> all = dubins_words(from, to, r);
  if (all.empty()) return std::nullopt;
  return all.front();
}

Pose2 dubins_at(const DubinsPath& path, double s) {
  Pose2 a = path.from;
  for (const DubinsPiece& p : path.pieces) {
    const double take = std::min(std::max(s, 0.0), p.length);
    a = drive(a, p, take, path.radius);
    s -= p.length;
    if (s <= 0) break;
  }
  return a;
}

std::vector<Pose2> sample_dubins(const DubinsPath& path, double arc_step, double line_step) {
  std::vector<Pose2> out{path.from};
  Pose2 a = path.from;
  for (const DubinsPiece& p : path.pieces) {
    if (!(p.length > 0)) continue;
    if (p.length < kTinyPiece) {  // no point of its own: its end is rounding away
      a = drive(a, p, p.length, path.radius);
      continue;
    }
    // An arc of at most 2 pi r takes at most 2 pi r / arc_step points; the cap
    // only keeps a count of absurd steps from overflowing.
    const double step = p.turn == 0 ? line_step : arc_step;
    const double count = std::min(std::ceil(p.length / step - 1e-9), 1e7);
    const int n = std::max(1, static_cast<int>(count));
    for (int i = 1; i <= n; ++i)
      out.push_back(drive(a, p, p.length * static_cast<double>(i) / n, path.radius));
    a = out.back();
  }
  return out;
}

}  // namespace laneplan::detail
