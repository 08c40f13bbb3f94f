// The grid search inside an intersection (docs/design.md §3.9): exact costs on
// hand-made maps, walls and gaps, corner cutting and knight's moves across
// lethal cells, unreachable cells, several sources, early stop, symmetry, and a
// Bellman-Ford oracle on random grids.
#include "grid/grid_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "laneplan/potential_map.hpp"
#include "map/potential_map_access.hpp"

namespace laneplan::detail {
namespace {

constexpr double kRes = 0.05;

// The combined layer, the one a search reads (the tests draw their maps on it).
std::vector<std::uint16_t>& cells(PotentialMap& m) { return PotentialMapAccess::combined(m); }
const std::vector<std::uint16_t>& cells(const PotentialMap& m) {
  return PotentialMapAccess::combined(m);
}
// A diagonal step costs ceil(4096 sqrt 2) / 4096 cell edges, a knight's move
// ceil(4096 sqrt 5) / 4096 (grid_search.hpp).
const double kSqrt2 = static_cast<double>(kDiagonalUnits) / kCostScale;
const double kSqrt5 = static_cast<double>(kKnightUnits) / kCostScale;

// A map drawn as it looks: rows[0] is the TOP row (the map stores the bottom row
// first). '#' = lethal, '*' = p0 (kPotentialScale), anything else = 0. Letters mark
// cells that a test looks up with at().
struct Sketch {
  std::vector<std::string> rows;
  PotentialMap map;

  explicit Sketch(std::vector<std::string> lines, double res = kRes) : rows(std::move(lines)) {
    const GridFrame f{
        static_cast<int>(rows.front().size()), static_cast<int>(rows.size()), res, {1.0, -2.0}};
    map = PotentialMapAccess::make(0, "", f);
    cells(map).assign(f.cell_count(), 0);
    for (int r = 0; r < f.height; ++r) {
      const std::string& line = rows[f.height - 1 - r];
      EXPECT_EQ(static_cast<int>(line.size()), f.width);
      for (int c = 0; c < f.width; ++c) {
        std::uint16_t v = 0;
        if (line[c] == '#') v = kLethal;
        if (line[c] == '*') v = kPotentialScale;
        cells(map)[f.index(c, r)] = v;
      }
    }
  }
  // The cell marked with `ch` (exactly one expected).
  std::int32_t at(char ch) const {
    for (int r = 0; r < map.frame().height; ++r) {
      const std::size_t c = rows[map.frame().height - 1 - r].find(ch);
      if (c != std::string::npos)
        return static_cast<std::int32_t>(map.frame().index(static_cast<int>(c), r));
    }
    ADD_FAILURE() << "no cell " << ch;
    return -1;
  }
};

PotentialMap random_map(std::mt19937& rng, int width, int height, double lethal_fraction) {
  PotentialMap m = PotentialMapAccess::make(0, "", {width, height, kRes, {}});
  cells(m).resize(static_cast<std::size_t>(width) * height);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<int> pot(0, kPotentialScale);
  for (auto& v : cells(m))
    v = u01(rng) < lethal_fraction ? kLethal : static_cast<std::uint16_t>(pot(rng));
  return m;
}

/// The cells a step from a to b passes besides its ends (a diagonal's two corner
/// cells, a knight's two middle cells), or false when b is not one of a's 16
/// neighbours. Written from the rule, not from the search's step table.
bool passed_cells(const PotentialMap& m, std::int32_t a, std::int32_t b,
                  std::vector<std::int32_t>& passed) {
  const int ac = a % m.frame().width, ar = a / m.frame().width;
  const int dc = b % m.frame().width - ac, dr = b / m.frame().width - ar;
  const auto cell = [&](int c, int r) { return static_cast<std::int32_t>(m.frame().index(c, r)); };
  passed.clear();
  if (std::abs(dc) + std::abs(dr) == 1) return true;
  if (std::abs(dc) == 1 && std::abs(dr) == 1) {
    passed = {cell(ac + dc, ar), cell(ac, ar + dr)};
    return true;
  }
  if (std::abs(dc) == 2 && std::abs(dr) == 1) {
    passed = {cell(ac + dc / 2, ar), cell(ac + dc / 2, ar + dr)};
    return true;
  }
  if (std::abs(dc) == 1 && std::abs(dr) == 2) {
    passed = {cell(ac, ar + dr / 2), cell(ac + dc, ar + dr / 2)};
    return true;
  }
  return false;
}

// Checks that path is a chain of 16-neighbours from `from` to `to` over passable
// cells, no step passing a lethal cell.
void expect_valid_path(const PotentialMap& m, const std::vector<std::int32_t>& path,
                       std::int32_t from, std::int32_t to) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), from);
  EXPECT_EQ(path.back(), to);
  std::vector<std::int32_t> passed;
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_NE(cells(m)[path[i]], kLethal) << "path cell " << path[i] << " is lethal";
    if (i == 0) continue;
    EXPECT_TRUE(passed_cells(m, path[i - 1], path[i], passed)) << path[i - 1] << "->" << path[i];
    for (std::int32_t p : passed) EXPECT_NE(cells(m)[p], kLethal) << "step passes " << p;
  }
}

/// The 16-connected distance over (dc, dr) cells on open ground, in cell edges:
/// orthogonal and knight's moves below the knight's direction, diagonal and
/// knight's moves above it.
double lattice(int dc, int dr) {
  const int hi = std::max(std::abs(dc), std::abs(dr)), lo = std::min(std::abs(dc), std::abs(dr));
  if (hi >= 2 * lo) return (hi - 2 * lo) + lo * kSqrt5;
  return (2 * lo - hi) * kSqrt2 + (hi - lo) * kSqrt5;
}

TEST(GridSearch, StraightCostsOnUniformZeroGrid) {
  // A . . . . . . . . .   costs 0, res, 2 res, ... along the row
  Sketch s({"A........."});
  const GridField f = grid_dijkstra(s.map, {s.at('A')}, {});
  for (int c = 0; c < 10; ++c) EXPECT_NEAR(f.metres(c), c * kRes, 1e-9) << c;
  EXPECT_EQ(f.parent[0], -1);
  EXPECT_EQ(extract_cells(f, 0), std::vector<std::int32_t>{0});
  EXPECT_EQ(extract_cells(f, 9).size(), 10u);
}

TEST(GridSearch, LatticeCostsOnUniformZeroGrid) {
  // 7 x 5, source bottom-left; every cell costs the 16-connected distance:
  //   . . . . . . .
  //   . . . . . . .
  //   . . . . . . .
  //   . . . . . . .
  //   A . . . . . .
  Sketch s({".......", ".......", ".......", ".......", "A......"});
  const GridField f = grid_dijkstra(s.map, {s.at('A')}, {});
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 7; ++c) {
      EXPECT_NEAR(f.metres(s.map.frame().index(c, r)), lattice(c, r) * kRes, 1e-9) << c << "," << r;
    }
  }
  // Pure diagonal: n * res * sqrt(2), n + 1 cells.
  EXPECT_NEAR(f.metres(s.map.frame().index(4, 4)), 4 * kRes * kSqrt2, 1e-9);
  const auto path = extract_cells(f, static_cast<std::int32_t>(s.map.frame().index(4, 4)));
  ASSERT_EQ(path.size(), 5u);
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(path[i], static_cast<std::int32_t>(s.map.frame().index(i, i)));
  // A knight's move: one step, sqrt 5 cells long; two of them to (4, 2).
  EXPECT_NEAR(f.metres(s.map.frame().index(2, 1)), kRes * kSqrt5, 1e-9);
  EXPECT_EQ(extract_cells(f, static_cast<std::int32_t>(s.map.frame().index(2, 1))).size(), 2u);
  EXPECT_NEAR(f.metres(s.map.frame().index(4, 2)), 2 * kRes * kSqrt5, 1e-9);
  EXPECT_EQ(extract_cells(f, static_cast<std::int32_t>(s.map.frame().index(4, 2))).size(), 3u);
}

TEST(GridSearch, TurnedStraightLinesCostWithinTheLatticeBound) {
  // On open ground every direction's grid distance is within 2.8 % of the
  // Euclidean one (8-connected: 8.2 %), the worst near 13.3°.
  Sketch s(std::vector<std::string>(41, std::string(81, '.')));
  cells(s.map)[s.map.frame().index(0, 0)] = 0;
  const GridField f = grid_dijkstra(s.map, {0}, {});
  double worst = 0.0;
  for (int r = 0; r <= 40; ++r)
    for (int c = 1; c <= 80; ++c) {
      const double ratio = f.metres(s.map.frame().index(c, r)) / (kRes * std::hypot(c, r));
      EXPECT_GE(ratio, 1.0 - 1e-12) << c << "," << r;
      worst = std::max(worst, ratio);
    }
  EXPECT_LE(worst, 1.0 / std::cos(std::atan(0.5) / 2) + 1e-4);
  EXPECT_GT(worst, 1.02);  // the bound is reached, not beaten: the grid is 16-connected
}

TEST(GridSearch, WeightScalesUniformPotentialCost) {
  // p = p0 everywhere: each step costs len * (1 + w).
  //   * * * * * *
  //   * * * * * *
  //   A * * * * *
  Sketch s({"******", "******", "A*****"});
  cells(s.map)[s.at('A')] = kPotentialScale;
  const std::int32_t straight = static_cast<std::int32_t>(s.map.frame().index(5, 0));
  const std::int32_t diag = static_cast<std::int32_t>(s.map.frame().index(2, 2));
  for (double w : {0.0, 0.5, 1.0, 3.0}) {
    GridSearchOptions opt;
    opt.weight = w;
    const GridField f = grid_dijkstra(s.map, {s.at('A')}, {}, opt);
    EXPECT_NEAR(f.metres(straight), 5 * kRes * (1 + w), 1e-9) << w;
    // The potential part of a step is rounded to whole units (half a unit at most:
    // w = 0.5 gives a diagonal of 5793 + 2896 or 2897 units).

    const double diag_units =
        static_cast<double>(StepCosts(w).step(StepKind::kDiagonal, 2 * kPotentialScale));
    EXPECT_NEAR(diag_units, kDiagonalUnits * (1 + w), 0.5 + 1e-6) << w;
    const double knight_units =
        static_cast<double>(StepCosts(w).step(StepKind::kKnight, 4 * kPotentialScale));
    EXPECT_NEAR(knight_units, kKnightUnits * (1 + w), 0.5 + 1e-6) << w;
    EXPECT_NEAR(f.metres(diag), 2 * diag_units * kRes / kCostScale, 1e-12) << w;
    EXPECT_NEAR(f.metres(diag), 2 * kRes * std::sqrt(2.0) * (1 + w), 1e-4) << w;
  }
  // w = 1 doubles the zero-potential cost.
  Sketch zero({"......", "......", "A....."});
  const GridField f0 = grid_dijkstra(zero.map, {zero.at('A')}, {});
  const GridField f1 = grid_dijkstra(s.map, {s.at('A')}, {});
  for (std::size_t i = 0; i < f0.cost.size(); ++i)
    EXPECT_NEAR(f1.metres(i), 2 * f0.metres(i), 1e-9);
}

TEST(GridSearch, HalfPotentialUsesMeanOfTheTwoCells) {
  // A (p = 0) next to B (p = p0): one step costs res * (1 + w * 0.5).
  Sketch s({"A*"});
  const GridField f = grid_dijkstra(s.map, {s.at('A')}, {});
  EXPECT_NEAR(f.metres(1), kRes * 1.5, 1e-12);
}

TEST(GridSearch, AKnightsMoveIsChargedTheMeanOfItsFourCells) {
  // A knight's move from A to B runs a quarter of its length in each of A, the
  // two middle cells and B: with one middle cell at p0 it costs
  // sqrt 5 res (1 + 1/4) (w = 1); the way round through the middle cells costs 4 res.
  //   # . B
  //   A * #
  Sketch s({"#.B", "A*#"});
  const GridField f = grid_dijkstra(s.map, {s.at('A')}, {});
  // Half a cost unit of rounding in the potential part.
  EXPECT_NEAR(f.metres(s.at('B')), kRes * kSqrt5 * 1.25, 0.5 * kRes / kCostScale);
  EXPECT_EQ(extract_cells(f, s.at('B')).size(), 2u);
}

TEST(GridSearch, WallWithGapPathGoesThroughGap) {
  //   . . . # . . .
  //   A . . # . . B
  //   . . . # . . .
  //   . . . . . . .   <- the gap, bottom row
  Sketch s({"...#...", "A..#..B", "...#...", "......."});
  const std::int32_t a = s.at('A'), b = s.at('B');
  const GridField f = grid_dijkstra(s.map, {a}, {});
  const auto path = extract_cells(f, b);
  expect_valid_path(s.map, path, a, b);
  const std::int32_t gap = static_cast<std::int32_t>(s.map.frame().index(3, 0));
  EXPECT_NE(std::find(path.begin(), path.end(), gap), path.end());
  // The wall's end blocks the diagonals (2,1)->(3,0) and (3,0)->(4,1), so the optimum
  // is a diagonal to (1,1), a knight's move through (2,1) and (2,0) into the gap,
  // and the same mirrored up to B (6,2).
  EXPECT_NEAR(f.metres(b), 2 * kRes * kSqrt2 + 2 * kRes * kSqrt5, 1e-9);
  for (std::size_t i = 0; i < f.cost.size(); ++i) {
    if (cells(s.map)[i] == kLethal) {
      EXPECT_TRUE(std::isinf(f.metres(i)));
      EXPECT_EQ(f.parent[i], -1);
    }
  }
}

TEST(GridSearch, DiagonalMayNotCutALethalCorner) {
  //   . B
  //   A #
  Sketch one({".B", "A#"});
  const GridField f = grid_dijkstra(one.map, {one.at('A')}, {});
  EXPECT_NEAR(f.metres(one.at('B')), 2 * kRes, 1e-9);  // around, not res * sqrt(2)
  EXPECT_EQ(extract_cells(f, one.at('B')).size(), 3u);

  //   # B
  //   A #     both corners lethal: B is unreachable
  Sketch both({"#B", "A#"});
  const GridField g = grid_dijkstra(both.map, {both.at('A')}, {});
  EXPECT_TRUE(std::isinf(g.metres(both.at('B'))));
}

TEST(GridSearch, AKnightsMoveMayNotCrossALethalCell) {
  //   . . B
  //   A # .     the knight's move A -> B crosses the lethal cell: up, then along
  Sketch one({"..B", "A#."});
  const GridField f = grid_dijkstra(one.map, {one.at('A')}, {});
  EXPECT_NEAR(f.metres(one.at('B')), 3 * kRes, 1e-9);
  //   . # B
  //   A . .     the other middle cell lethal: along, then up (a diagonal up
  //             would cut its corner)
  Sketch other({".#B", "A.."});
  const GridField g = grid_dijkstra(other.map, {other.at('A')}, {});
  EXPECT_NEAR(g.metres(other.at('B')), 3 * kRes, 1e-9);
  //   . . B
  //   A . .     open: one knight's move
  Sketch open({"..B", "A.."});
  const GridField h = grid_dijkstra(open.map, {open.at('A')}, {});
  EXPECT_NEAR(h.metres(open.at('B')), kRes * kSqrt5, 1e-9);
}

TEST(GridSearch, UnreachableTargetIsInfWithEmptyPath) {
  //   A . # . .
  //   . . # B .
  //   . . # . .
  Sketch s({"A.#..", "..#B.", "..#.."});
  const std::int32_t b = s.at('B');
  for (const auto& targets : {std::vector<std::int32_t>{}, std::vector<std::int32_t>{b}}) {
    const GridField f = grid_dijkstra(s.map, {s.at('A')}, targets);
    EXPECT_TRUE(std::isinf(f.metres(b)));
    EXPECT_EQ(f.parent[b], -1);
    EXPECT_TRUE(extract_cells(f, b).empty());
  }
}

TEST(GridSearch, MultipleSourcesTakeTheNearer) {
  //   A . . . . . T . C
  Sketch s({"A.....T.C"});
  const GridField f = grid_dijkstra(s.map, {s.at('A'), s.at('C')}, {});
  EXPECT_NEAR(f.metres(s.at('T')), 2 * kRes, 1e-9);
  EXPECT_EQ(extract_cells(f, s.at('T')).front(), s.at('C'));
  EXPECT_EQ(f.metres(s.at('A')), 0.0);
  EXPECT_EQ(f.metres(s.at('C')), 0.0);
  EXPECT_NEAR(f.metres(4), 4 * kRes, 1e-9);  // midway-left cell belongs to A
  EXPECT_EQ(extract_cells(f, 4).front(), s.at('A'));
}

TEST(GridSearch, InvalidSourcesAndTargetsAreIgnored) {
  //   # A .
  Sketch s({"#A."});
  const GridField f = grid_dijkstra(s.map, {0, -1, 3, 99, s.at('A'), s.at('A')}, {});
  EXPECT_TRUE(std::isinf(f.metres(0)));  // lethal source: not a source
  EXPECT_NEAR(f.metres(2), kRes, 1e-12);
  const GridField none = grid_dijkstra(s.map, {0}, {});
  for (GridCost c : none.cost) EXPECT_EQ(c, kUnreached);
  // Only invalid targets: stops at once, sources still at 0.
  const GridField g = grid_dijkstra(s.map, {s.at('A')}, {0, -5, 77});
  EXPECT_EQ(g.metres(s.at('A')), 0.0);
}

TEST(GridSearch, RejectsMalformedMapAndWeight) {
  Sketch s({"A.."});
  PotentialMap bad = s.map;
  cells(bad).pop_back();
  EXPECT_THROW(grid_dijkstra(bad, {0}, {}), std::invalid_argument);
  GridSearchOptions neg;
  neg.weight = -1.0;
  EXPECT_THROW(grid_dijkstra(s.map, {0}, {}, neg), std::invalid_argument);
  PotentialMap empty;
  EXPECT_TRUE(grid_dijkstra(empty, {0}, {}).cost.empty());
}

TEST(GridSearch, CellOf) {
  Sketch s({"....", "...."}, 0.5);  // origin (1, -2), 4 x 2 cells of 0.5 m
  EXPECT_EQ(cell_of(s.map, {1.0, -2.0}), 0);
  EXPECT_EQ(cell_of(s.map, {1.49, -1.51}), 0);
  EXPECT_EQ(cell_of(s.map, {1.5, -2.0}), 1);
  EXPECT_EQ(cell_of(s.map, {2.99, -1.01}), 7);
  EXPECT_EQ(cell_of(s.map, {2.25, -1.25}), static_cast<std::int32_t>(s.map.frame().index(2, 1)));
  EXPECT_EQ(cell_of(s.map, {3.0, -1.5}), -1);  // right edge is outside (half-open)
  EXPECT_EQ(cell_of(s.map, {2.0, -1.0}), -1);  // top edge
  EXPECT_EQ(cell_of(s.map, {0.99, -1.5}), -1);
  EXPECT_EQ(cell_of(s.map, {1.5, -2.01}), -1);
  EXPECT_EQ(cell_of(s.map, {std::nan(""), -1.5}), -1);
  EXPECT_EQ(cell_of(s.map, {1e300, -1.5}), -1);
  EXPECT_EQ(cell_of(PotentialMap{}, {0.0, 0.0}), -1);
}

TEST(GridSearch, EarlyStopGivesTheSameTargetCosts) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const PotentialMap m = random_map(rng, 30, 25, 0.2);
    const std::int32_t n = m.frame().width * m.frame().height;
    std::uniform_int_distribution<std::int32_t> cell(0, n - 1);
    std::vector<std::int32_t> sources = {cell(rng), cell(rng)};
    std::vector<std::int32_t> targets = {cell(rng), cell(rng), cell(rng)};
    const GridField full = grid_dijkstra(m, sources, {});
    const GridField early = grid_dijkstra(m, sources, targets);
    for (std::int32_t t : targets) {
      // The early search is a prefix of the full one: bit-identical.
      EXPECT_EQ(early.metres(t), full.metres(t)) << trial;
      EXPECT_EQ(extract_cells(early, t), extract_cells(full, t)) << trial;
    }
  }
}

TEST(GridSearch, EarlyStopSettlesFewerCells) {
  // A target next to the source on a big open grid: the search stops long before
  // the far corner is reached.
  Sketch s({std::string(50, '.'), std::string(50, '.'), "AT" + std::string(48, '.')});
  const GridField f = grid_dijkstra(s.map, {s.at('A')}, {s.at('T')});
  EXPECT_NEAR(f.metres(s.at('T')), kRes, 1e-12);
  EXPECT_TRUE(std::isinf(f.metres(s.map.frame().index(49, 2))));
}

TEST(GridSearch, CostsAreSymmetric) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const PotentialMap m = random_map(rng, 20, 16, 0.15);
    std::vector<std::int32_t> passable;
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(cells(m).size()); ++i) {
      if (cells(m)[i] != kLethal) passable.push_back(i);
    }
    std::uniform_int_distribution<std::size_t> pick(0, passable.size() - 1);
    std::vector<std::int32_t> cells;
    for (int k = 0; k < 6; ++k) cells.push_back(passable[pick(rng)]);
    std::vector<GridField> fields;
    for (std::int32_t c : cells) fields.push_back(grid_dijkstra(m, {c}, {}));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      for (std::size_t j = 0; j < cells.size(); ++j) {
        // Integer costs: exactly equal both ways.
        EXPECT_EQ(fields[i].cost[cells[j]], fields[j].cost[cells[i]])
            << trial << " " << i << " " << j;
      }
    }
  }
}

// Independent oracle: Bellman-Ford relaxation of every 16-neighbour edge until
// nothing changes, with the step cost written straight from its definition in
// grid_search.hpp (integer units of resolution / kCostScale; a step's cells from
// passed_cells above).
std::vector<GridCost> bellman_ford(const PotentialMap& m, const std::vector<std::int32_t>& sources,
                                   double w) {
  std::vector<GridCost> d(cells(m).size(), kUnreached);
  auto lethal = [&](int c, int r) { return cells(m)[m.frame().index(c, r)] == kLethal; };
  for (std::int32_t s : sources) {
    if (cells(m)[s] != kLethal) d[s] = 0;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (int r = 0; r < m.frame().height; ++r) {
      for (int c = 0; c < m.frame().width; ++c) {
        if (lethal(c, r) || d[m.frame().index(c, r)] == kUnreached) continue;
        for (int dr = -2; dr <= 2; ++dr) {
          for (int dc = -2; dc <= 2; ++dc) {
            const int nc = c + dc, nr = r + dr;
            if (!m.frame().in_bounds(nc, nr) || lethal(nc, nr)) continue;
            std::vector<std::int32_t> passed;
            const auto u = static_cast<std::int32_t>(m.frame().index(c, r));
            const auto v = static_cast<std::int32_t>(m.frame().index(nc, nr));
            if (u == v || !passed_cells(m, u, v, passed)) continue;
            if (std::any_of(passed.begin(), passed.end(),
                            [&](std::int32_t i) { return cells(m)[i] == kLethal; }))
              continue;
            const int steps2 = dc * dc + dr * dr;  // 1, 2 or 5
            const double base = steps2 == 1 ? 4096.0 : steps2 == 2 ? 5793.0 : 9159.0;
            // A diagonal is charged its ends, a knight its four cells.
            double sum = static_cast<double>(cells(m)[u]) + cells(m)[v];
            double n = 2.0;
            if (steps2 == 5) {
              for (std::int32_t i : passed) sum += cells(m)[i];
              n = 4.0;
            }
            const double per_potential = base * w / (n * kPotentialScale);
            const GridCost step = static_cast<GridCost>(base) +
                                  static_cast<GridCost>(std::floor(per_potential * sum + 0.5));
            const GridCost cand = d[m.frame().index(c, r)] + step;
            if (cand < d[m.frame().index(nc, nr)]) {  // strictly positive steps: terminates
              d[m.frame().index(nc, nr)] = cand;
              changed = true;
            }
          }
        }
      }
    }
  }
  return d;
}

TEST(GridSearchOracle, MatchesBellmanFordOnRandomGrids) {
  std::mt19937 rng(2026);
  for (int trial = 0; trial < 60; ++trial) {
    const PotentialMap m = random_map(rng, 12, 9, 0.2);
    std::uniform_int_distribution<std::int32_t> cell(0, m.frame().width * m.frame().height - 1);
    std::vector<std::int32_t> sources = {cell(rng)};
    if (trial % 3 == 0) sources.push_back(cell(rng));
    GridSearchOptions opt;
    opt.weight = std::vector<double>{0.0, 1.0, 4.0}[trial % 3];
    const GridField f = grid_dijkstra(m, sources, {}, opt);
    const std::vector<GridCost> want = bellman_ford(m, sources, opt.weight);
    for (std::size_t i = 0; i < want.size(); ++i) {
      if (want[i] == kUnreached) {
        EXPECT_TRUE(std::isinf(f.metres(i))) << trial << " cell " << i;
        EXPECT_TRUE(extract_cells(f, static_cast<std::int32_t>(i)).empty());
        continue;
      }
      EXPECT_EQ(f.cost[i], want[i]) << trial << " cell " << i;
      // The parent chain is a valid path whose recomputed cost equals the field.
      const auto path = extract_cells(f, static_cast<std::int32_t>(i));
      ASSERT_FALSE(path.empty());
      EXPECT_NE(std::find(sources.begin(), sources.end(), path.front()), sources.end());
      expect_valid_path(m, path, path.front(), static_cast<std::int32_t>(i));
    }
  }
}

TEST(GridSearchOracle, AStarAndStoredFieldsAgreeWithDijkstra) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 40; ++trial) {
    const PotentialMap m = random_map(rng, 25, 18, 0.2);
    std::uniform_int_distribution<std::int32_t> cell(0, m.frame().width * m.frame().height - 1);
    const std::int32_t a = cell(rng), b = cell(rng);
    GridSearchOptions opt;
    opt.weight = std::vector<double>{0.0, 1.0, 3.0}[trial % 3];
    const GridField full = grid_dijkstra(m, {a}, {}, opt);
    const GridField astar = grid_dijkstra(m, {a}, {b}, opt, true);
    EXPECT_EQ(astar.cost[b], full.cost[b]) << trial;
    const std::vector<std::uint32_t> f32 = grid_field32(m, a, opt);
    if (cells(m)[a] == kLethal) {
      EXPECT_TRUE(f32.empty());
      continue;
    }
    ASSERT_EQ(f32.size(), full.cost.size());
    for (std::size_t i = 0; i < f32.size(); ++i) {
      if (full.cost[i] == kUnreached) {
        EXPECT_EQ(f32[i], std::numeric_limits<std::uint32_t>::max());
      } else {
        EXPECT_EQ(f32[i], full.cost[i]);
      }
    }
    // Walking down the stored field from b reaches a, over passable neighbours,
    // and the walk's recomputed cost is the field's value.
    const StepCosts steps(opt.weight);
    const std::vector<std::int32_t> down = descend_field(m, steps, f32, b);
    if (full.cost[b] == kUnreached) {
      EXPECT_TRUE(down.empty());
      continue;
    }
    expect_valid_path(m, down, b, a);
    GridCost sum = 0;
    std::vector<std::int32_t> passed;
    for (std::size_t k = 1; k < down.size(); ++k) {
      ASSERT_TRUE(passed_cells(m, down[k - 1], down[k], passed));
      const int dc = down[k] % m.frame().width - down[k - 1] % m.frame().width;
      const int dr = down[k] / m.frame().width - down[k - 1] / m.frame().width;
      const StepKind kind = dc * dc + dr * dr == 1   ? StepKind::kOrthogonal
                            : dc * dc + dr * dr == 2 ? StepKind::kDiagonal
                                                     : StepKind::kKnight;
      auto p = static_cast<std::uint32_t>(cells(m)[down[k]]) + cells(m)[down[k - 1]];
      if (kind == StepKind::kKnight)
        for (std::int32_t i : passed) p += cells(m)[i];
      sum += steps.step(kind, p);
    }
    EXPECT_EQ(sum, full.cost[b]) << trial;
  }
}

TEST(GridSearchOracle, ABoundedPathIsTheSameOrNone) {
  // grid_path with max_cost: the unbounded path and cost when they are within it,
  // none when the cost is over it (against Dijkstra's cost, the oracle above).
  std::mt19937 rng(5);
  int none = 0, same = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const PotentialMap m = random_map(rng, 25, 18, 0.15);
    std::uniform_int_distribution<std::int32_t> cell(0, m.frame().width * m.frame().height - 1);
    const std::int32_t a = cell(rng), b = cell(rng);
    const GridField full = grid_dijkstra(m, {a}, {});
    if (cells(m)[a] == kLethal || full.cost[b] == kUnreached) continue;
    const GridPath unbounded = grid_path(m, a, b);
    for (const GridCost bound : {full.cost[b] - 1, full.cost[b], full.cost[b] + 1000}) {
      GridSearchOptions opt;
      opt.max_cost = bound;
      const GridPath p = grid_path(m, a, b, opt);
      if (bound < full.cost[b]) {
        EXPECT_TRUE(p.cells.empty()) << trial;
        EXPECT_EQ(p.cost, kUnreached) << trial;
        ++none;
      } else {
        EXPECT_EQ(p.cost, full.cost[b]) << trial;
        EXPECT_EQ(p.cells, unbounded.cells) << trial;
        ++same;
      }
    }
  }
  EXPECT_GT(none, 10);
  EXPECT_GT(same, 20);
}

TEST(GridSearch, AStarStopsEarlyOnOpenGround) {
  Sketch s({std::string(60, '.'), std::string(60, '.'), "A...T" + std::string(55, '.')});
  const GridField f = grid_dijkstra(s.map, {s.at('A')}, {s.at('T')}, {}, true);
  EXPECT_NEAR(f.metres(s.at('T')), 4 * kRes, 1e-12);
  EXPECT_EQ(f.cost[s.map.frame().index(59, 0)], kUnreached);  // never reached behind the goal
  EXPECT_EQ(extract_cells(f, s.at('T')).size(), 5u);
}

TEST(GridSearch, SegmentPassableAndCost) {
  // Row 1 has a wall with a gap at column 4; the top row is at p0.
  //   * * * * * * * *
  //   # # # # . # # #
  //   . . . . . . . .
  Sketch s({"********", "####.###", "........"}, 1.0);  // origin (1, -2), 1 m cells
  auto pt = [&](double c, double r) { return Point2{1.0 + c, -2.0 + r}; };
  EXPECT_TRUE(segment_passable(s.map, pt(0.5, 0.5), pt(7.5, 0.5)));
  EXPECT_NEAR(segment_cost(s.map, pt(0.5, 0.5), pt(7.5, 0.5), 1.0), 7.0, 1e-12);
  // Through the gap, straight up: 0.5 m on the bottom row at 0, 1 m in the gap at 0,
  // 0.5 m in the top row at p0 (x 2 with w = 1).
  EXPECT_TRUE(segment_passable(s.map, pt(4.5, 0.5), pt(4.5, 2.5)));
  EXPECT_NEAR(segment_cost(s.map, pt(4.5, 0.5), pt(4.5, 2.5), 1.0), 0.5 + 1.0 + 0.5 * 2, 1e-12);
  EXPECT_NEAR(segment_cost(s.map, pt(4.5, 0.5), pt(4.5, 2.5), 0.0), 2.0, 1e-12);
  // Through the wall: not passable, infinite cost.
  EXPECT_FALSE(segment_passable(s.map, pt(1.5, 0.5), pt(1.5, 2.5)));
  EXPECT_TRUE(std::isinf(segment_cost(s.map, pt(1.5, 0.5), pt(1.5, 2.5), 1.0)));
  // Exactly through the corner of the gap cell and a wall cell: touches both.
  EXPECT_FALSE(segment_passable(s.map, pt(3.0, 0.0), pt(5.0, 2.0)));
  // Leaving the grid.
  EXPECT_FALSE(segment_passable(s.map, pt(0.5, 0.5), pt(8.5, 0.5)));
  EXPECT_FALSE(segment_passable(s.map, pt(0.5, 0.5), pt(std::nan(""), 0.5)));
}

TEST(GridSearch, SegmentsThroughALethalCornerAreRejectedWhateverTheirEnds) {
  // Cell (2, 1) lethal, 1 m cells; the line x + y = 3 (origin (1, -2)) touches only
  // its corner. Every sub-segment through that corner must be rejected like the
  // whole one, however its end points round.
  //   . . . .
  //   . . # .
  //   . . . .
  Sketch s({"....", "..#.", "...."}, 1.0);
  auto pt = [&](double x, double y) { return Point2{1.0 + x, -2.0 + y}; };
  EXPECT_FALSE(segment_passable(s.map, pt(1.0, 2.0), pt(3.0, 0.0)));
  for (int k = 1; k < 300; ++k) {
    const double f = k / 301.0, g = 1.0 - 0.7 * f;
    const double x0 = 1.0 + 0.9 * f / 3, x1 = 2.0 + g;  // straddle x = 2
    EXPECT_FALSE(segment_passable(s.map, pt(x0, 3.0 - x0), pt(x1, 3.0 - x1))) << k;
  }
}

}  // namespace
}  // namespace laneplan::detail
