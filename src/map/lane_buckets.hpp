// A uniform bucket grid over lane bounding boxes: which lanes can meet a box, in
// time proportional to the answer instead of the lane count. Map::build asks it once
// per intersection (boundary crossings, potential maps), so that building a garage of
// 10^5 lanes and 10^3 intersections is not a product of the two.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "laneplan/map.hpp"

namespace laneplan::detail {

class LaneBuckets {
 public:
  /// `cell`: bucket size in metres (> 0). Any segments with `start` and `end`
  /// (lanes, obstacle edges).
  template <typename Segment>
  LaneBuckets(const std::vector<Segment>& lanes, double cell) : cell_(cell), lanes_(lanes.size()) {
    for (std::size_t i = 0; i < lanes.size(); ++i) {
      const Segment& l = lanes[i];
      const long x0 = key(std::min(l.start.x, l.end.x)), x1 = key(std::max(l.start.x, l.end.x));
      const long y0 = key(std::min(l.start.y, l.end.y)), y1 = key(std::max(l.start.y, l.end.y));
      // A lane over many buckets (a long diagonal, an absurd map) goes to a list
      // every query returns instead: memory stays linear in the lanes.
      if (static_cast<double>(x1 - x0 + 1) * static_cast<double>(y1 - y0 + 1) > kMaxBuckets) {
        large_.push_back(i);
        continue;
      }
      for (long x = x0; x <= x1; ++x)
        for (long y = y0; y <= y1; ++y) buckets_[pack(x, y)].push_back(i);
    }
  }

  /// Indices of the lanes whose bounding box may meet [x0, x1] x [y0, y1] (a
  /// superset: the caller tests exactly), sorted, each once.
  std::vector<std::size_t> query(double x0, double y0, double x1, double y1) const {
    std::vector<std::size_t> out;
    for_each(x0, y0, x1, y1, [&](std::size_t i) {
      out.push_back(i);
      return true;
    });
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  /// As query(), without allocating: visit(i) for every such lane, possibly more
  /// than once and in no order, until visit returns false. Returns false when it
  /// was stopped.
  template <typename Visit>
  bool for_each(double x0, double y0, double x1, double y1, Visit&& visit) const {
    for (std::size_t i : large_)
      if (!visit(i)) return false;
    if (!(x0 <= x1 && y0 <= y1)) return true;
    // A box over more buckets than there are filled ones: every lane.
    const double span =
        (static_cast<double>(key(x1)) - key(x0) + 1) * (static_cast<double>(key(y1)) - key(y0) + 1);
    if (span > 4.0 * static_cast<double>(buckets_.size()) + 1024) {
      for (std::size_t i = 0; i < lanes_; ++i)
        if (!visit(i)) return false;
      return true;
    }
    for (long x = key(x0); x <= key(x1); ++x) {
      for (long y = key(y0); y <= key(y1); ++y) {
        const auto it = buckets_.find(pack(x, y));
        if (it == buckets_.end()) continue;
        for (std::size_t i : it->second)
          if (!visit(i)) return false;
      }
    }
    return true;
  }

 private:
  static constexpr double kMaxBuckets = 256;
  /// Map coordinates are validated finite and far below 2^31 buckets of a metre.
  long key(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static std::uint64_t pack(long x, long y) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) |
           static_cast<std::uint32_t>(y);
  }
  double cell_;
  std::size_t lanes_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> buckets_;
  std::vector<std::size_t> large_;
};

}  // namespace laneplan::detail
