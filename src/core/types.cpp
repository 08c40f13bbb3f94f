#include "laneplan/types.hpp"

namespace laneplan {

const char* to_string(AreaKind kind) {
  switch (kind) {
    case AreaKind::kPassage:
      return "passage";
    case AreaKind::kIntersection:
      return "intersection";
    case AreaKind::kParking:
      return "parking";
    case AreaKind::kObstacle:
      return "obstacle";
  }
  return "unknown";
}

}  // namespace laneplan
