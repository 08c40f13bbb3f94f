// One Map and one Planner shared by several threads give the same results as a
// single thread (queries are const; search buffers are per thread).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <future>
#include <numeric>
#include <random>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {
namespace {

TEST(PlannerThreads, ConcurrentQueriesMatchSequential) {
  GarageSpec spec;
  spec.width = 40;
  spec.length = 60;
  spec.long_passages = 2;
  spec.cross_passages = 2;
  spec.occupancy_resolution = 0.1;
  const auto map = Map::build(generate_garage(spec));
  const Planner planner(map);
  const auto pts = sample_free_points(*map, 400, 11);
  ASSERT_EQ(pts.size(), 400u);
  std::vector<PlanResult> expected;
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2)
    expected.push_back(planner.plan({pts[i].x, pts[i].y, 0}, {pts[i + 1].x, pts[i + 1].y, 0}));

  constexpr int kThreads = 4;
  const std::size_t strides[kThreads] = {1, 3, 7, 9};  // coprime to 200 queries
  std::vector<std::vector<PlanResult>> got(kThreads, std::vector<PlanResult>(expected.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      // Each thread walks the queries in a different order.
      for (std::size_t k = 0; k < expected.size(); ++k) {
        const std::size_t q = (k * strides[t] + t) % expected.size();
        got[t][q] =
            planner.plan({pts[2 * q].x, pts[2 * q].y, 0}, {pts[2 * q + 1].x, pts[2 * q + 1].y, 0});
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(got[t].size(), expected.size());
    for (std::size_t q = 0; q < expected.size(); ++q) {
      EXPECT_EQ(got[t][q].status, expected[q].status);
      EXPECT_EQ(got[t][q].length, expected[q].length);
      ASSERT_EQ(got[t][q].path.size(), expected[q].path.size());
      for (std::size_t i = 0; i < expected[q].path.size(); ++i) {
        EXPECT_EQ(got[t][q].path[i].x, expected[q].path[i].x);
        EXPECT_EQ(got[t][q].path[i].y, expected[q].path[i].y);
      }
    }
  }
}

// Intersection queries and fallbacks on a map nobody has queried yet: the
// threads race to build the crossing fields and the fallback grid (built once,
// under std::call_once) and still get the single-thread answers.
TEST(PlannerThreads, LazyGridsBuiltOnceUnderConcurrentFirstUse) {
  GarageSpec spec;
  spec.width = 40;
  spec.length = 50;
  spec.long_passages = 2;
  spec.cross_passages = 2;
  spec.occupancy_resolution = 0.1;
  const MapData data = generate_garage(spec);
  MapData closed = data;
  for (std::size_t i = 0; i < closed.lanes.size(); ++i) closed.lanes[i].closed = i % 3 != 0;
  SampleOptions inter;
  inter.passages = inter.parkings = false;
  inter.intersections = true;
  for (const MapData* d : {&data, static_cast<const MapData*>(&closed)}) {
    const auto reference = Map::build(*d);
    const auto pts = sample_free_points(*reference, 60, 5, inter);
    ASSERT_EQ(pts.size(), 60u);
    std::vector<PlanResult> expected;
    for (std::size_t i = 0; i + 1 < pts.size(); i += 2)
      expected.push_back(
          Planner(reference).plan({pts[i].x, pts[i].y, 0}, {pts[i + 1].x, pts[i + 1].y, 0}));
    if (d == &closed) {
      const auto fallbacks =
          std::count_if(expected.begin(), expected.end(),
                        [](const PlanResult& r) { return r.plan_case == PlanCase::kFallback; });
      EXPECT_GT(fallbacks, 0);  // so the fallback grid's first use races too
    }
    const auto fresh = Map::build(*d);  // nothing built on first use yet
    const Planner planner(fresh);
    constexpr int kThreads = 4;
    std::vector<std::vector<PlanResult>> got(kThreads, std::vector<PlanResult>(expected.size()));
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
      threads.emplace_back([&, t] {
        for (std::size_t k = 0; k < expected.size(); ++k) {
          const std::size_t q = (k + 7 * t) % expected.size();
          got[t][q] = planner.plan({pts[2 * q].x, pts[2 * q].y, 0},
                                   {pts[2 * q + 1].x, pts[2 * q + 1].y, 0});
        }
      });
    }
    for (auto& th : threads) th.join();
    for (int t = 0; t < kThreads; ++t) {
      for (std::size_t q = 0; q < expected.size(); ++q) {
        EXPECT_EQ(got[t][q].status, expected[q].status);
        EXPECT_EQ(got[t][q].plan_case, expected[q].plan_case);
        EXPECT_EQ(got[t][q].cost, expected[q].cost);
        EXPECT_EQ(got[t][q].path.size(), expected[q].path.size());
      }
    }
  }
}

// --- PlannerThreads.StressEveryCaseOnAFreshMap --------------------------------

/// Queries each thread plans: LANEPLAN_STRESS_QUERIES, or 10000 (9 x 10^4 plans
/// in all, 16 s of CPU in Release; a ThreadSanitizer run may ask for fewer).
std::size_t stress_queries() {
  const char* env = std::getenv("LANEPLAN_STRESS_QUERIES");
  if (env == nullptr) return 10000;
  const unsigned long n = std::strtoul(env, nullptr, 10);
  return n > 0 ? n : 10000;
}

std::uint64_t bits_of(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

/// FNV-1a over 64-bit words: one answer's path, bit for bit, in 8 bytes, so
/// that 10^4 reference answers stay small (under ThreadSanitizer too).
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::uint64_t v) {
    for (int k = 0; k < 8; ++k) {
      h ^= (v >> (8 * k)) & 0xff;
      h *= 1099511628211ull;
    }
  }
};

/// What must be equal between two plans of one query: status, case, length and
/// cost bit for bit, and every path point (x, y, theta, lane) by its bits.
struct Answer {
  PlanStatus status = PlanStatus::kNoPath;
  PlanCase plan_case = PlanCase::kCase1;
  std::uint64_t length = 0, cost = 0;
  std::size_t points = 0, legs = 0;
  std::uint64_t path = 0;
  std::string message;

  bool operator==(const Answer& o) const {
    return status == o.status && plan_case == o.plan_case && length == o.length && cost == o.cost &&
           points == o.points && legs == o.legs && path == o.path && message == o.message;
  }
};

Answer answer_of(const PlanResult& r) {
  Answer a;
  a.status = r.status;
  a.plan_case = r.plan_case;
  a.length = bits_of(r.length);
  a.cost = bits_of(r.cost);
  a.points = r.path.size();
  a.legs = r.legs.size();
  a.message = r.message;
  Fnv h;
  for (const PathPoint& p : r.path) {
    h.add(bits_of(p.x));
    h.add(bits_of(p.y));
    h.add(bits_of(p.theta));
    h.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(p.lane)));
  }
  a.path = h.h;
  return a;
}

/// Draws the stress queries from a map: every case of PlanCase, on-lane points,
/// points anywhere (some fail the checks), requests with via-points, a blocked
/// square, and closures (all lanes closed: the fallback).
class StressQueries {
 public:
  StressQueries(const Map& map, std::uint64_t seed) : map_(map), rng_(seed) {
    passage_ = sample_free_points(map, 500, seed);
    SampleOptions inter;
    inter.passages = inter.parkings = false;
    inter.intersections = true;
    intersection_ = sample_free_points(map, 500, seed + 1, inter);
    for (std::size_t i = 0; i < map.data().lanes.size(); ++i) {
      const std::string& id = map.data().lanes[i].id;
      all_ids_.push_back(id.empty() ? "#" + std::to_string(i) : id);
    }
    for (const Lane& l : map.lanes()) {
      for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const Point2 p{l.start.x + t * (l.end.x - l.start.x),
                       l.start.y + t * (l.end.y - l.start.y)};
        if (map.static_cell(p) == StaticCell::kFree) on_lane_.push_back(p);
      }
    }
  }
  bool ready() const { return !passage_.empty() && !intersection_.empty() && !on_lane_.empty(); }

  /// Query i; the kind cycles so that each one is drawn at fixed shares.
  PlanRequest make(std::size_t i) {
    PlanRequest r;
    switch (i % 16) {
      case 0:
      case 1:
      case 2:  // Case 1
        set(r, pick(passage_), pick(passage_));
        break;
      case 3:  // on a lane (in passages and, on turning lanes, in intersections)
        set(r, pick(on_lane_), pick(on_lane_));
        break;
      case 4:
      case 5:  // Case 2, or the same intersection
        set(r, pick(intersection_), pick(intersection_));
        break;
      case 6:
        set(r, pick(passage_), pick(intersection_));
        break;
      case 7:
        set(r, pick(intersection_), pick(passage_));
        break;
      case 8:
        set(r, pick(on_lane_), pick(passage_));
        break;
      case 9: {  // anywhere in the bounds: off the network, in obstacles, outside
        const Bounds2 b = map_.bounds();
        std::uniform_real_distribution<double> x(b.min_x - 1, b.max_x + 1),
            y(b.min_y - 1, b.max_y + 1);
        set(r, {x(rng_), y(rng_)}, pick(passage_));
        break;
      }
      case 10: {  // a via-point on a lane; every 4th time a blocked square too
        set(r, pick(passage_), pick(intersection_));
        const Point2 v = pick(on_lane_);
        r.via.push_back({v.x, v.y, 0});
        if (i % 64 == 10) {  // each plan copies a grid and runs a field: dear
          const Point2 c = pick(intersection_);
          r.blocked.push_back({{c.x - 0.4, c.y - 0.4},
                               {c.x + 0.4, c.y - 0.4},
                               {c.x + 0.4, c.y + 0.4},
                               {c.x - 0.4, c.y + 0.4}});
        }
        break;
      }
      case 11:  // a few lanes closed (often a fallback on this small map), every 2nd time
        if (i % 32 == 11) {
          set(r, pick(passage_), pick(passage_));
          std::uniform_int_distribution<std::size_t> id(0, all_ids_.size() - 1);
          for (int k = 0; k < 3; ++k) r.closed_lanes.push_back(all_ids_[id(rng_)]);
          break;
        }
        [[fallthrough]];
      case 12:  // every lane closed, every 4th time (each plan searches the whole grid)
        if (i % 64 == 12) {
          set(r, pick(passage_), pick(passage_));
          r.closed_lanes = all_ids_;
          break;
        }
        [[fallthrough]];
      default:
        set(r, pick(passage_), pick(intersection_));
        if (i % 2) std::swap(r.start, r.goal);
    }
    return r;
  }

 private:
  Point2 pick(const std::vector<Point2>& v) {
    return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng_)];
  }
  static void set(PlanRequest& r, Point2 s, Point2 g) {
    r.start = {s.x, s.y, 0};
    r.goal = {g.x, g.y, 0};
  }

  const Map& map_;
  std::mt19937_64 rng_;
  std::vector<Point2> passage_, intersection_, on_lane_;
  std::vector<std::string> all_ids_;
};

// One fresh Map, 8 threads, every case: the lazily built crossing fields and
// fallback grid go to whichever thread comes first, and each thread, walking
// the queries in its own order, gets the single-thread answer of a second
// fresh Map built from the same data, bit for bit.
TEST(PlannerThreads, StressEveryCaseOnAFreshMap) {
  GarageSpec spec;  // small, so that 8 x 10^4 plans stay cheap
  spec.width = 30;
  spec.length = 40;
  spec.long_passages = 2;
  spec.cross_passages = 2;
  spec.occupancy_resolution = 0.1;
  const MapData data = generate_garage(spec);
  const auto reference_map = Map::build(data);
  const auto fresh = Map::build(data);  // nobody queries it before the threads

  const std::size_t n = stress_queries();
  StressQueries draw(*reference_map, 20261215);
  ASSERT_TRUE(draw.ready());
  std::vector<PlanRequest> queries;
  for (std::size_t i = 0; i < n; ++i) queries.push_back(draw.make(i));

  const auto t0 = std::chrono::steady_clock::now();
  const Planner reference(reference_map);
  std::vector<Answer> expected;
  std::vector<std::size_t> cases(6, 0);
  for (const PlanRequest& q : queries) {
    const PlanResult r = reference.plan(q);
    expected.push_back(answer_of(r));
    if (r.ok()) ++cases[static_cast<std::size_t>(r.plan_case)];
  }
  const double single_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Every case of the paper and the fallback, among the successful plans.
  if (n >= 64) {
    for (PlanCase c :
         {PlanCase::kCase1, PlanCase::kCase2, PlanCase::kPassageToIntersection,
          PlanCase::kIntersectionToPassage, PlanCase::kSameIntersection, PlanCase::kFallback})
      ASSERT_GT(cases[static_cast<std::size_t>(c)], 0u) << "no successful " << to_string(c);
  }

  constexpr int kThreads = 8;
  const Planner planner(fresh);
  std::vector<std::size_t> mismatches(kThreads, 0), first_bad(kThreads, n);
  std::promise<void> go;
  const std::shared_future<void> start = go.get_future().share();
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      std::vector<std::size_t> order(n);
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::shuffle(order.begin(), order.end(), std::mt19937_64(static_cast<std::uint64_t>(t)));
      start.wait();  // all at once, so the first uses race
      for (const std::size_t q : order) {
        if (answer_of(planner.plan(queries[q])) == expected[q]) continue;
        if (mismatches[t]++ == 0) first_bad[t] = q;
      }
    });
  }
  const auto t1 = std::chrono::steady_clock::now();
  go.set_value();
  for (auto& th : threads) th.join();
  const double threads_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  std::printf("[ stress   ] %zu queries: %.2f s single-thread, %.2f s for %d threads\n", n,
              single_s, threads_s, kThreads);
  for (int t = 0; t < kThreads; ++t)
    EXPECT_EQ(mismatches[t], 0u) << "thread " << t << ", first at query " << first_bad[t];
}

}  // namespace
}  // namespace laneplan
