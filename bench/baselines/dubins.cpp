#include "baselines/dubins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace laneplan::baselines {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double mod2pi(double a) {
  double r = std::fmod(a, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  // fmod of a value just below a multiple of 2 pi can round up to 2 pi itself.
  if (r >= kTwoPi) r -= kTwoPi;
  return r;
}

// Piece kinds of each word: +1 left, 0 straight, -1 right.
constexpr int kKinds[6][3] = {{1, 0, 1},  {-1, 0, -1}, {1, 0, -1},
                              {-1, 0, 1}, {-1, 1, -1}, {1, -1, 1}};

// Moves pose p along one piece of normalised length t (radius r).
Pose2 advance(Pose2 p, int kind, double t, double r) {
  if (kind == 0) {
    p.x += r * t * std::cos(p.theta);
    p.y += r * t * std::sin(p.theta);
  } else if (kind > 0) {
    p.x += r * (std::sin(p.theta + t) - std::sin(p.theta));
    p.y += r * (-std::cos(p.theta + t) + std::cos(p.theta));
    p.theta += t;
  } else {
    p.x += r * (-std::sin(p.theta - t) + std::sin(p.theta));
    p.y += r * (std::cos(p.theta - t) - std::cos(p.theta));
    p.theta -= t;
  }
  return p;
}

}  // namespace

const char* to_string(DubinsWord word) {
  static const char* const kNames[6] = {"LSL", "RSR", "LSR", "RSL", "RLR", "LRL"};
  return kNames[static_cast<int>(word)];
}

// The formulas work in the frame where a is at the origin and b on the x axis at
// distance d (in radii); alpha and beta are the headings of a and b in that frame.
std::optional<DubinsPath> dubins_word(const Pose2& a, const Pose2& b, double radius,
                                      DubinsWord word) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double d = std::hypot(dx, dy) / radius;
  const double phi = d > 0.0 ? std::atan2(dy, dx) : 0.0;
  const double al = mod2pi(a.theta - phi);
  const double be = mod2pi(b.theta - phi);
  const double sa = std::sin(al), ca = std::cos(al);
  const double sb = std::sin(be), cb = std::cos(be);
  const double cab = std::cos(al - be);
  double t = 0.0, p = 0.0, q = 0.0;
  switch (word) {
    case DubinsWord::kLSL: {
      const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
      if (p2 < 0.0) return std::nullopt;
      const double tmp = std::atan2(cb - ca, d + sa - sb);
      t = mod2pi(-al + tmp);
      p = std::sqrt(p2);
      q = mod2pi(be - tmp);
      break;
    }
    case DubinsWord::kRSR: {
      const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
      if (p2 < 0.0) return std::nullopt;
      const double tmp = std::atan2(ca - cb, d - sa + sb);
      t = mod2pi(al - tmp);
      p = std::sqrt(p2);
      q = mod2pi(-be + tmp);
      break;
    }
    case DubinsWord::kLSR: {
      const double p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
      if (p2 < 0.0) return std::nullopt;
      p = std::sqrt(p2);
      const double tmp = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
      t = mod2pi(-al + tmp);
      q = mod2pi(-be + tmp);
      break;
    }
    case DubinsWord::kRSL: {
      const double p2 = -2.0 + d * d + 2.0 * cab - 2.0 * d * (sa + sb);
      if (p2 < 0.0) return std::nullopt;
      p = std::sqrt(p2);
      const double tmp = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
      t = mod2pi(al - tmp);
      q = mod2pi(be - tmp);
      break;
    }
    case DubinsWord::kRLR: {
      const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
      if (std::abs(c) > 1.0) return std::nullopt;
      p = mod2pi(kTwoPi - std::acos(c));
      t = mod2pi(al - std::atan2(ca - cb, d - sa + sb) + p / 2.0);
      q = mod2pi(al - be - t + p);
      break;
    }
    case DubinsWord::kLRL: {
      const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
      if (std::abs(c) > 1.0) return std::nullopt;
      p = mod2pi(kTwoPi - std::acos(c));
      t = mod2pi(-al - std::atan2(ca - cb, d + sa - sb) + p / 2.0);
      q = mod2pi(be - al - t + p);
      break;
    }
  }
  DubinsPath path;
  path.start = a;
  path.radius = radius;
  path.word = word;
  path.pieces = {t, p, q};
  return path;
}

DubinsPath dubins_shortest(const Pose2& a, const Pose2& b, double radius) {
  DubinsPath best;
  double best_len = std::numeric_limits<double>::infinity();
  for (int w = 0; w < 6; ++w) {
    const auto path = dubins_word(a, b, radius, static_cast<DubinsWord>(w));
    if (path && path->length() < best_len) {
      best_len = path->length();
      best = *path;
    }
  }
  return best;
}

Pose2 DubinsPath::at(double s) const {
  double u = std::clamp(s, 0.0, length()) / radius;
  Pose2 p = start;
  const int* kinds = kKinds[static_cast<int>(word)];
  for (int i = 0; i < 3; ++i) {
    const double t = std::min(u, pieces[i]);
    p = advance(p, kinds[i], t, radius);
    u -= t;
    if (u <= 0.0) break;
  }
  return p;
}

std::vector<Pose2> DubinsPath::sample(double step) const {
  const double len = length();
  const int n = std::max(1, static_cast<int>(std::ceil(len / step - 1e-9)));
  std::vector<Pose2> out;
  out.reserve(n + 1);
  for (int i = 0; i <= n; ++i) out.push_back(at(len * i / n));
  return out;
}

}  // namespace laneplan::baselines
