// The bundled demo garage (data/garage/garage.yaml) for the unit tests that plan
// on it: its path, and the map loaded once per test binary.
#pragma once

#include <memory>
#include <string>

#include "laneplan/io.hpp"
#include "laneplan/map.hpp"

namespace laneplan::test {

inline const std::string kDemoGarage = LANEPLAN_SOURCE_DIR "/data/garage/garage.yaml";

inline std::shared_ptr<const Map> demo_garage() {
  static const std::shared_ptr<const Map> map = Map::build(io::load_map(kDemoGarage));
  return map;
}

}  // namespace laneplan::test
