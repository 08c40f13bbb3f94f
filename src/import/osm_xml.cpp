#include "import/osm_xml.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <pugixml.hpp>
#include <set>
#include <system_error>

#include "io/limits.hpp"

namespace laneplan::import::detail {

namespace {

bool parse_id(const char* text, OsmId& id) {
  const char* end = text + std::strlen(text);
  const auto [ptr, ec] = std::from_chars(text, end, id);
  return ec == std::errc() && ptr == end && ptr != text;
}

bool parse_double(const char* text, double& value) {
  const char* end = text + std::strlen(text);
  const auto [ptr, ec] = std::from_chars(text, end, value, std::chars_format::general);
  return ec == std::errc() && ptr == end && ptr != text;
}

std::string quoted(const char* text) {
  std::string s(text);
  if (s.size() > 40) s = s.substr(0, 40) + "...";
  return "\"" + s + "\"";
}

std::string at_byte(const pugi::xml_node& node) {
  return " (at byte " + std::to_string(node.offset_debug()) + ")";
}

// Reads <tag k= v=/> children; a missing k or a repeated key is reported.
void read_tags(const pugi::xml_node& element, const std::string& name, const Reporter& report,
               OsmTags& tags) {
  for (const pugi::xml_node& tag : element.children("tag")) {
    const pugi::xml_attribute k = tag.attribute("k");
    if (!k) {
      report.error(-1, name, "tag without k attribute" + at_byte(tag));
      continue;
    }
    if (find_tag(tags, k.value()) != nullptr) {
      report.warning(-1, name, "tag " + quoted(k.value()) + " repeated; the first value is kept");
      continue;
    }
    tags.emplace_back(k.value(), tag.attribute("v").value());
  }
}

// False for elements JOSM marks deleted or invisible.
bool present(const pugi::xml_node& element) {
  const pugi::xml_attribute action = element.attribute("action");
  if (action && std::strcmp(action.value(), "delete") == 0) return false;
  const pugi::xml_attribute visible = element.attribute("visible");
  return !(visible && std::strcmp(visible.value(), "false") == 0);
}

// Reads the id attribute; reports and returns false when missing or not an integer.
bool read_id(const pugi::xml_node& element, const char* kind, const Reporter& report, OsmId& id) {
  const pugi::xml_attribute attribute = element.attribute("id");
  if (!attribute) {
    report.error(-1, kind, std::string(kind) + " without id" + at_byte(element));
    return false;
  }
  if (!parse_id(attribute.value(), id)) {
    report.error(-1, std::string(kind) + " " + attribute.value(),
                 "id " + quoted(attribute.value()) + " is not an integer" + at_byte(element));
    return false;
  }
  return true;
}

bool read_coordinate(const pugi::xml_node& element, const char* key, double limit,
                     const std::string& name, const Reporter& report, double& value) {
  const pugi::xml_attribute attribute = element.attribute(key);
  if (!attribute) {
    report.error(-1, name, std::string(key) + " is missing");
    return false;
  }
  if (!parse_double(attribute.value(), value) || !std::isfinite(value)) {
    report.error(-1, name, std::string(key) + " " + quoted(attribute.value()) + " is not a number");
    return false;
  }
  if (!(std::fabs(value) <= limit)) {
    report.error(-1, name,
                 std::string(key) + " " + attribute.value() + " is out of range [-" +
                     std::to_string(static_cast<int>(limit)) + ", " +
                     std::to_string(static_cast<int>(limit)) + "]");
    return false;
  }
  return true;
}

}  // namespace

const std::string* find_tag(const OsmTags& tags, std::string_view key) {
  for (const auto& [k, v] : tags) {
    if (k == key) return &v;
  }
  return nullptr;
}

std::string osm_name(std::string_view kind, OsmId id) {
  return std::string(kind) + " " + std::to_string(id);
}

// Ids already read, per element kind; a repeat is an error and is dropped.
struct SeenIds {
  std::set<OsmId> nodes, ways, relations;

  bool first(const Reporter& report, const char* kind, OsmId id) {
    std::set<OsmId>& ids = kind[0] == 'n' ? nodes : kind[0] == 'w' ? ways : relations;
    if (ids.insert(id).second) return true;
    report.error(
        -1, osm_name(kind, id),
        std::string("duplicate ") + kind + " id " + std::to_string(id) + "; the first one is kept");
    return false;
  }
};

void read_node(const pugi::xml_node& element, OsmId id, const Reporter& report, SeenIds& seen,
               OsmData& out) {
  const std::string name = osm_name("node", id);
  OsmNode node;
  node.id = id;
  const bool lat_ok = read_coordinate(element, "lat", 90.0, name, report, node.lat);
  const bool lon_ok = read_coordinate(element, "lon", 180.0, name, report, node.lon);
  read_tags(element, name, report, node.tags);
  if (lat_ok && lon_ok && seen.first(report, "node", id)) out.nodes.push_back(std::move(node));
}

void read_way(const pugi::xml_node& element, OsmId id, const Reporter& report, SeenIds& seen,
              OsmData& out) {
  const std::string name = osm_name("way", id);
  OsmWay way;
  way.id = id;
  bool ok = true;
  for (const pugi::xml_node& nd : element.children("nd")) {
    OsmId ref = 0;
    const pugi::xml_attribute attribute = nd.attribute("ref");
    if (!attribute || !parse_id(attribute.value(), ref)) {
      report.error(-1, name,
                   std::string("nd ref ") + (attribute ? quoted(attribute.value()) : "missing") +
                       " is not an integer node id" + at_byte(nd));
      ok = false;
      continue;
    }
    way.nodes.push_back(ref);
  }
  read_tags(element, name, report, way.tags);
  if (ok && seen.first(report, "way", id)) out.ways.push_back(std::move(way));
}

// One <member>; false (after reporting) when its type or ref is bad.
bool read_member(const pugi::xml_node& m, const std::string& name, const Reporter& report,
                 OsmMember& member) {
  member.type = m.attribute("type").value();
  member.role = m.attribute("role").value();
  const pugi::xml_attribute ref = m.attribute("ref");
  if (member.type != "node" && member.type != "way" && member.type != "relation") {
    report.error(-1, name,
                 "member type " + quoted(member.type.c_str()) + " is not node, way or relation" +
                     at_byte(m));
    return false;
  }
  if (!ref || !parse_id(ref.value(), member.ref)) {
    report.error(-1, name,
                 std::string("member ref ") + (ref ? quoted(ref.value()) : "missing") +
                     " is not an integer id" + at_byte(m));
    return false;
  }
  return true;
}

void read_relation(const pugi::xml_node& element, OsmId id, const Reporter& report, SeenIds& seen,
                   OsmData& out) {
  const std::string name = osm_name("relation", id);
  OsmRelation relation;
  relation.id = id;
  bool ok = true;
  for (const pugi::xml_node& m : element.children("member")) {
    OsmMember member;
    if (read_member(m, name, report, member)) {
      relation.members.push_back(std::move(member));
    } else {
      ok = false;
    }
  }
  read_tags(element, name, report, relation.tags);
  if (ok && seen.first(report, "relation", id)) out.relations.push_back(std::move(relation));
}

void parse_osm(std::string_view text, const Reporter& report, OsmData& out) {
  // The document tree is many times the text (io/limits.hpp): refuse first.
  if (text.size() > io::limits::kMaxDocumentBytes) {
    report.error(-1, "",
                 "OSM XML file of " + std::to_string(text.size()) +
                     " bytes is above the limit of " +
                     io::limits::bytes_text(io::limits::kMaxDocumentBytes) + " (" +
                     std::to_string(io::limits::kMaxDocumentBytes) + " bytes)");
    return;
  }
  pugi::xml_document document;
  const pugi::xml_parse_result result =
      document.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_auto);
  if (!result) {
    report.error(-1, "",
                 std::string("malformed XML: ") + result.description() + " at byte " +
                     std::to_string(result.offset));
    return;
  }
  const pugi::xml_node root = document.child("osm");
  if (!root) {
    report.error(-1, "", "no <osm> root element: not an OSM XML file");
    return;
  }
  SeenIds seen;
  for (const pugi::xml_node& element : root.children()) {
    if (element.type() != pugi::node_element) continue;
    const std::string tag_name = element.name();
    if (tag_name != "node" && tag_name != "way" && tag_name != "relation") continue;
    if (!present(element)) continue;
    OsmId id = 0;
    if (!read_id(element, tag_name.c_str(), report, id)) continue;
    if (tag_name == "node") {
      read_node(element, id, report, seen, out);
    } else if (tag_name == "way") {
      read_way(element, id, report, seen, out);
    } else {
      read_relation(element, id, report, seen, out);
    }
  }
}

}  // namespace laneplan::import::detail
