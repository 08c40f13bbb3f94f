// The random garages every property draws from: a generator over GarageSpec
// with the ranges each property picks, and the words a failing case is printed
// in (so a regression table can be written from them).
#pragma once

#include <rapidcheck.h>

#include <cstdint>
#include <sstream>
#include <string>

#include "laneplan/demo/garage.hpp"

namespace laneplan::proptest {

/// Inclusive ranges of the garage's layout; widths and lengths are drawn per
/// passage (cell), so the garage grows with its passages.
struct GarageRanges {
  int long_min = 2, long_max = 4;                  ///< long passages
  int cross_min = 2, cross_max = 3;                ///< cross passages
  int cell_width_min = 17, cell_width_max = 25;    ///< metres a long passage
  int cell_length_min = 20, cell_length_max = 44;  ///< metres a cross passage
  /// Draw the occupancy image's resolution (none, 0.05 or 0.1 m); else none.
  bool occupancy = true;
  /// Draw the lane pieces' length (10 or 100 m); else the spec's default.
  bool pieces = false;
};

/// GarageSpecs in the ranges; the layout seed is 0 (the demo's pillars) in about
/// half of them.
inline rc::Gen<GarageSpec> gen_garage(const GarageRanges& g) {
  return rc::gen::apply(
      [](int nlong, int ncross, int wcell, int lcell, int occ, bool short_pieces,
         std::uint64_t seed, GarageRanges r) {
        GarageSpec s;
        s.long_passages = nlong;
        s.cross_passages = ncross;
        s.width = nlong * static_cast<double>(wcell);
        s.length = ncross * static_cast<double>(lcell);
        s.occupancy_resolution = occ == 0 ? 0.0 : (occ == 1 ? 0.05 : 0.1);
        if (r.pieces) s.lane_piece_length = short_pieces ? 10.0 : 100.0;
        s.seed = seed;
        return s;
      },
      rc::gen::inRange(g.long_min, g.long_max + 1), rc::gen::inRange(g.cross_min, g.cross_max + 1),
      rc::gen::inRange(g.cell_width_min, g.cell_width_max + 1),
      rc::gen::inRange(g.cell_length_min, g.cell_length_max + 1),
      g.occupancy ? rc::gen::inRange(0, 3) : rc::gen::just(0), rc::gen::arbitrary<bool>(),
      rc::gen::oneOf(rc::gen::just<std::uint64_t>(0), rc::gen::arbitrary<std::uint64_t>()),
      rc::gen::just(g));
}

/// "GarageSpec{width=…, length=…, long=…, cross=…, occupancy_resolution=…,
/// lane_piece_length=…, seed=…}", every number to 17 digits.
inline std::string describe(const GarageSpec& s) {
  std::ostringstream out;
  out.precision(17);
  out << "GarageSpec{width=" << s.width << ", length=" << s.length << ", long=" << s.long_passages
      << ", cross=" << s.cross_passages << ", occupancy_resolution=" << s.occupancy_resolution
      << ", lane_piece_length=" << s.lane_piece_length << ", seed=" << s.seed << "}";
  return out.str();
}

}  // namespace laneplan::proptest
