// What the benchmark programs share: the demo garage's path, the generated demo
// garage built once, and the scaled garages of the scaling benchmarks.
#pragma once

#include <memory>

#include "laneplan/demo/garage.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace laneplan::bench {

inline const char* const kDemoManifest = LANEPLAN_SOURCE_DIR "/data/garage/garage.yaml";

/// The generated demo garage (GarageSpec's defaults), built on first use with its
/// grids prepared, so that no timed query pays for them.
inline const std::shared_ptr<const Map>& demo_map() {
  static const std::shared_ptr<const Map> map = [] {
    auto m = Map::build(generate_garage(GarageSpec{}));
    laneplan::prepare_grids(*m);
    return m;
  }();
  return map;
}

/// k times the demo's width and length, k times as many long and cross passages.
inline GarageSpec scaled_spec(int k) {
  GarageSpec spec;
  spec.width = 75.0 * k;
  spec.length = 128.0 * k;
  spec.long_passages = 4 * k;
  spec.cross_passages = 3 * k;
  return spec;
}

}  // namespace laneplan::bench
