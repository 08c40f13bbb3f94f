// The bundled demo garage (data/garage/garage.yaml) for the unit tests that plan
// on it: its path, and the map loaded once per test binary; and turned, moved
// and mirrored copies of the generated one.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"

namespace laneplan::test {

inline const std::string kDemoGarage = LANEPLAN_SOURCE_DIR "/data/garage/garage.yaml";

inline std::shared_ptr<const Map> demo_garage() {
  static const std::shared_ptr<const Map> map = Map::build(io::load_map(kDemoGarage));
  return map;
}

/// A copy of the generated demo garage turned by `degrees`, mirrored (x -> -x
/// first) and moved by `shift`: for the tests that plan on maps not drawn along
/// the axes.
struct GarageCopy {
  const char* name;
  double degrees;
  Point2 shift;
  bool mirror;
};

/// The copy, without the occupancy image (an image cannot be turned); built once
/// per name.
inline std::shared_ptr<const Map> garage_copy(const GarageCopy& c) {
  static std::map<std::string, std::shared_ptr<const Map>> built;
  auto it = built.find(c.name);
  if (it != built.end()) return it->second;
  GarageSpec spec;
  spec.occupancy_resolution = 0.0;
  RigidMotion m;
  m.angle = c.degrees * 3.14159265358979323846 / 180;
  m.shift = c.shift;
  m.mirror = c.mirror;
  return built[c.name] = Map::build(transformed(generate_garage(spec), m));
}

}  // namespace laneplan::test
