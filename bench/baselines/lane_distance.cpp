#include "baselines/lane_distance.hpp"

#include <algorithm>
#include <cmath>

namespace laneplan::baselines {

LaneDistanceField::LaneDistanceField(const Map& map, double band)
    : grid_(map.static_layer().frame()), band_(band) {
  const int w = grid_.width;
  const int h = grid_.height;
  const double res = grid_.resolution;
  d_.assign(static_cast<std::size_t>(w) * h, static_cast<float>(band_));
  if (w <= 0 || h <= 0) return;
  // Squared distances while splatting: one sqrt per cell at the end.
  std::vector<float> d2(d_.size(), static_cast<float>(band_ * band_));
  for (const Lane& lane : map.lanes()) {
    const double x0 = std::min(lane.start.x, lane.end.x) - band_;
    const double x1 = std::max(lane.start.x, lane.end.x) + band_;
    const double y0 = std::min(lane.start.y, lane.end.y) - band_;
    const double y1 = std::max(lane.start.y, lane.end.y) + band_;
    const int c0 = std::max(0, static_cast<int>(std::floor((x0 - grid_.origin.x) / res)));
    const int c1 = std::min(w - 1, static_cast<int>(std::floor((x1 - grid_.origin.x) / res)));
    const int r0 = std::max(0, static_cast<int>(std::floor((y0 - grid_.origin.y) / res)));
    const int r1 = std::min(h - 1, static_cast<int>(std::floor((y1 - grid_.origin.y) / res)));
    const double ux = lane.end.x - lane.start.x;
    const double uy = lane.end.y - lane.start.y;
    const double uu = ux * ux + uy * uy;
    for (int r = r0; r <= r1; ++r) {
      const double py = grid_.origin.y + (r + 0.5) * res - lane.start.y;
      float* row = d2.data() + static_cast<std::size_t>(r) * w;
      for (int c = c0; c <= c1; ++c) {
        const double px = grid_.origin.x + (c + 0.5) * res - lane.start.x;
        double t = uu > 0.0 ? (px * ux + py * uy) / uu : 0.0;
        t = std::clamp(t, 0.0, 1.0);
        const double ex = px - t * ux;
        const double ey = py - t * uy;
        const float dd = static_cast<float>(ex * ex + ey * ey);
        if (dd < row[c]) row[c] = dd;
      }
    }
  }
  for (std::size_t i = 0; i < d_.size(); ++i) d_[i] = std::sqrt(d2[i]);
}

double LaneDistanceField::at(Point2 p) const {
  const int c = static_cast<int>(std::floor((p.x - grid_.origin.x) / grid_.resolution));
  const int r = static_cast<int>(std::floor((p.y - grid_.origin.y) / grid_.resolution));
  if (!grid_.in_bounds(c, r)) return band_;
  return at(c, r);
}

}  // namespace laneplan::baselines
