// The local frame (docs/design.md §3.15): the demo garage, occupancy image
// included, moved to UTM-like coordinates is built and planned relative to a
// whole-kilometre offset, and every accessor, plan and cleaning result comes out
// in the map frame: the same geometry's values near the origin plus the shift.
#include <gtest/gtest.h>

#include <cmath>

#include "demo_garage.hpp"
#include "laneplan/coverage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/io.hpp"
#include "laneplan/planner.hpp"
#include "map/local_frame.hpp"
#include "map/map_impl.hpp"

namespace laneplan {
namespace {

using test::kDemoGarage;

const Point2 kShift{512345.678, 5412345.678};
/// Moving the garage rounds its coordinates at 1e-9 m: positions agree to this.
constexpr double kPositionSlack = 1e-6;

struct Garages {
  std::shared_ptr<const Map> near, far;
};

/// The far garage, and the same geometry near the origin: its shift taken off
/// again, exactly (each far coordinate lies within a factor of two of the
/// shift). The garage as drawn would differ by the far copy's rounding, which
/// moves cells at exact ties of the grid.
const Garages& garages() {
  static const Garages g = [] {
    const MapData far = detail::moved(io::load_map(kDemoGarage), kShift);
    return Garages{Map::build(detail::moved(far, {-kShift.x, -kShift.y})), Map::build(far)};
  }();
  return g;
}

Point2 shifted(Point2 p) { return {p.x + kShift.x, p.y + kShift.y}; }

void expect_moved(Point2 near, Point2 far, const char* what) {
  EXPECT_NEAR(far.x, near.x + kShift.x, kPositionSlack) << what;
  EXPECT_NEAR(far.y, near.y + kShift.y, kPositionSlack) << what;
}

void expect_moved(const Path& near, const Path& far) {
  ASSERT_EQ(near.size(), far.size());
  for (std::size_t i = 0; i < near.size(); ++i)
    expect_moved({near[i].x, near[i].y}, {far[i].x, far[i].y}, "path point");
}

TEST(LocalFrame, OnlyAFarMapHasAnOffsetOfWholeKilometres) {
  const Garages& g = garages();
  EXPECT_EQ(detail::impl_of(*g.near).offset.x, 0.0);
  EXPECT_EQ(detail::impl_of(*g.near).offset.y, 0.0);
  const Point2 o = detail::impl_of(*g.far).offset;
  EXPECT_EQ(std::fmod(o.x, 1000.0), 0.0);
  EXPECT_EQ(std::fmod(o.y, 1000.0), 0.0);
  const Bounds2 b = g.far->bounds();
  EXPECT_LE(std::abs(o.x - (b.min_x + b.max_x) / 2), 500.0 + kPositionSlack);
  EXPECT_LE(std::abs(o.y - (b.min_y + b.max_y) / 2), 500.0 + kPositionSlack);
  // The stages read the local frame: lanes within a kilometre of its origin.
  for (const Lane& l : detail::impl_of(*g.far).network->lanes())
    EXPECT_LT(std::abs(l.start.x) + std::abs(l.start.y), 2000.0);
}

TEST(LocalFrame, AccessorsAnswerInTheMapFrame) {
  const Map& near = *garages().near;
  const Map& far = *garages().far;
  ASSERT_EQ(near.lane_count(), far.lane_count());
  for (LaneIndex i = 0; i < static_cast<LaneIndex>(near.lane_count()); ++i) {
    expect_moved(near.lane(i).start, far.lane(i).start, "lane start");
    expect_moved(near.lane(i).end, far.lane(i).end, "lane end");
    EXPECT_EQ(near.successors(i), far.successors(i));
  }
  expect_moved({near.bounds().min_x, near.bounds().min_y}, {far.bounds().min_x, far.bounds().min_y},
               "bounds");
  expect_moved(near.static_layer().frame().origin, far.static_layer().frame().origin,
               "static layer origin");
  ASSERT_EQ(near.potential_maps().size(), far.potential_maps().size());
  for (std::size_t k = 0; k < near.potential_maps().size(); ++k)
    expect_moved(near.potential_maps()[k].frame().origin, far.potential_maps()[k].frame().origin,
                 "potential map origin");
  for (const Point2& p : sample_free_points(near, 200, 3)) {
    const Point2 q = shifted(p);
    EXPECT_EQ(near.static_cell(p), far.static_cell(q));
    EXPECT_EQ(near.in_map(p), far.in_map(q));
    EXPECT_EQ(near.locate(p).has_value(), far.locate(q).has_value());
    const auto a = near.closest_lanes(p), b = far.closest_lanes(q);
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a[0].lane, b[0].lane);
    EXPECT_NEAR(a[0].distance, b[0].distance, kPositionSlack);
    expect_moved(a[0].foot, b[0].foot, "closest foot");
  }
}

TEST(LocalFrame, PlansComeOutInTheMapFrame) {
  const Planner near(garages().near), far(garages().far);
  const auto pts = sample_free_points(near.map(), 40, 11);
  for (std::size_t i = 0; i + 2 < pts.size(); i += 3) {
    PlanRequest r;
    r.start = {pts[i].x, pts[i].y, 0};
    r.via = {{pts[i + 1].x, pts[i + 1].y, 0}};
    r.goal = {pts[i + 2].x, pts[i + 2].y, 0};
    PlanRequest m = r;
    for (Pose2* p : {&m.start, &m.via[0], &m.goal}) {
      p->x += kShift.x;
      p->y += kShift.y;
    }
    const PlanResult a = near.plan(r), b = far.plan(m);
    ASSERT_EQ(a.status, b.status) << a.message << " / " << b.message;
    if (!a.ok()) continue;
    EXPECT_NEAR(a.cost, b.cost, 1e-6 * a.cost);
    expect_moved(a.path, b.path);
    ASSERT_EQ(a.start_cut.size(), b.start_cut.size());
    for (std::size_t k = 0; k < a.start_cut.size(); ++k)
      expect_moved(a.start_cut[k], b.start_cut[k], "start cut");
    ASSERT_EQ(a.legs.size(), b.legs.size());
    for (std::size_t k = 0; k < a.legs.size(); ++k)
      if (!a.legs[k].goal_cut.empty())
        expect_moved(a.legs[k].goal_cut.back(), b.legs[k].goal_cut.back(), "leg goal cut");
  }
}

TEST(LocalFrame, MessagesNameThePointAsTheCallerWroteIt) {
  const Planner far(garages().far);
  const PlanResult r = far.plan(Pose2{kShift.x - 500, kShift.y, 0}, Pose2{kShift.x, kShift.y, 0});
  EXPECT_EQ(r.status, PlanStatus::kStartOutsideMap);
  EXPECT_NE(r.message.find("start (511845.678, 5412345.678)"), std::string::npos) << r.message;
}

TEST(LocalFrame, CleaningComesOutInTheMapFrame) {
  const Planner near(garages().near), far(garages().far);
  const Point2 s = sample_free_points(near.map(), 1, 5).front();
  LaneTourOptions to;
  to.start = Pose2{s.x, s.y, 0};
  LaneTourOptions tf = to;
  tf.start = Pose2{s.x + kShift.x, s.y + kShift.y, 0};
  const LaneTour a = plan_lane_tour(near, to), b = plan_lane_tour(far, tf);
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_EQ(a.status, b.status);
  EXPECT_EQ(a.lanes, b.lanes);
  EXPECT_NEAR(a.length, b.length, 1e-6 * a.length);
  expect_moved(a.path, b.path);

  MissionOptions mo;
  mo.areas = {"K-1-1", "K-9-2"};
  mo.start = to.start;
  MissionOptions mf = mo;
  mf.start = tf.start;
  const Mission x = plan_mission(near, mo), y = plan_mission(far, mf);
  ASSERT_TRUE(x.ok()) << x.message;
  ASSERT_EQ(x.status, y.status);
  EXPECT_NEAR(x.length, y.length, 1e-6 * x.length);
  expect_moved(x.path, y.path);
  ASSERT_EQ(x.areas.size(), y.areas.size());
  for (std::size_t k = 0; k < x.areas.size(); ++k) {
    EXPECT_EQ(x.areas[k].covered, y.areas[k].covered);
    ASSERT_EQ(x.areas[k].swaths.size(), y.areas[k].swaths.size());
    for (std::size_t w = 0; w < x.areas[k].swaths.size(); ++w)
      expect_moved(x.areas[k].swaths[w].front(), y.areas[k].swaths[w].front(), "swath");
  }
}

}  // namespace
}  // namespace laneplan
