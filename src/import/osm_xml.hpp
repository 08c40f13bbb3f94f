// OSM XML (as JOSM and Lanelet2 write it) read into plain structs with pugixml.
// Elements with action="delete" or visible="false" are left out, as JOSM means
// them; every problem is reported, naming the element ("node 7", "way -5").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "import/import_common.hpp"

namespace laneplan::import::detail {

using OsmId = std::int64_t;
/// Tags in file order; a key appears once (a repeated key is reported, first kept).
using OsmTags = std::vector<std::pair<std::string, std::string>>;

struct OsmNode {
  OsmId id = 0;
  double lat = 0.0;  ///< degrees, in [-90, 90]
  double lon = 0.0;  ///< degrees, in [-180, 180]
  OsmTags tags;
};

struct OsmWay {
  OsmId id = 0;
  std::vector<OsmId> nodes;  ///< node refs in stored order
  OsmTags tags;
};

struct OsmMember {
  std::string type;  ///< "node", "way" or "relation"
  OsmId ref = 0;
  std::string role;
};

struct OsmRelation {
  OsmId id = 0;
  std::vector<OsmMember> members;
  OsmTags tags;
};

struct OsmData {
  std::vector<OsmNode> nodes;
  std::vector<OsmWay> ways;
  std::vector<OsmRelation> relations;
};

/// The value of tag `key`, or nullptr.
const std::string* find_tag(const OsmTags& tags, std::string_view key);

/// Parses text into out. Malformed XML is one error (pugixml's description and
/// the byte offset); otherwise every element with a bad id, coordinate, ref or
/// member, and every duplicate id within a kind, is an error naming it, and the
/// bad element is left out. References are not resolved here.
void parse_osm(std::string_view text, const Reporter& report, OsmData& out);

/// "node 7", "way -5", "relation 12".
std::string osm_name(std::string_view kind, OsmId id);

}  // namespace laneplan::import::detail
