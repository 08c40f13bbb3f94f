// What the benchmark programs share: the demo garage's path and the scaled
// garages of the scaling benchmarks.
#pragma once

#include "laneplan/demo/garage.hpp"

namespace laneplan::bench {

inline const char* const kDemoManifest = LANEPLAN_SOURCE_DIR "/data/garage/garage.yaml";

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
