// The map manifest (docs/design.md §2): a small YAML file that names the semantic and
// occupancy files and sets the build parameters. Every problem becomes a
// Diagnostic; no yaml-cpp exception leaves this file.
#include <yaml-cpp/yaml.h>

#include <exception>
#include <map>
#include <optional>
#include <string>

#include "io/parts.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map_options.hpp"

namespace laneplan::io {

namespace {

constexpr int kSupportedVersion = 1;
const char* const kTopLevelKeys[] = {"laneplan_map", "name", "semantic", "occupancy", "parameters"};

struct Reporter {
  const std::string& file;
  Diagnostics& diagnostics;

  void add(Severity severity, const std::string& message) const {
    diagnostics.push_back({severity, file, -1, "", message});
  }
  void error(const std::string& message) const { add(Severity::kError, message); }
  void warning(const std::string& message) const { add(Severity::kWarning, message); }
};

// yaml-cpp marks are 0-based; editors count from 1. Nodes made without a source
// position carry a null mark (-1) and get no prefix.
std::string at_line(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return "";
  return "line " + std::to_string(mark.line + 1) + ": ";
}

const char* type_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Undefined:
      break;
  }
  return "an undefined node";
}

bool is_known_top_level(const std::string& key) {
  for (const char* known : kTopLevelKeys) {
    if (key == known) return true;
  }
  return false;
}

// The one parameter that is a word, not a number (MapOptions::connect).
constexpr const char* kConnectKey = "connect";

std::string known_parameter_keys() {
  std::string out;
  for (const auto& spec : map_parameter_specs()) {
    if (!out.empty()) out += ", ";
    out += spec.key;
  }
  return out + ", " + kConnectKey;
}

const MapParameterSpec* find_spec(const std::string& key) {
  for (const auto& spec : map_parameter_specs()) {
    if (key == spec.key) return &spec;
  }
  return nullptr;
}

// Scalar keys of a mapping in file order, with their value nodes. yaml-cpp keeps
// duplicate keys (and lookups silently return the first), so they are reported
// here instead of being lost.
std::vector<std::pair<std::string, YAML::Node>> mapping_entries(const YAML::Node& map,
                                                                const std::string& where,
                                                                const Reporter& report) {
  std::vector<std::pair<std::string, YAML::Node>> entries;
  std::map<std::string, int> seen;
  for (const auto& item : map) {
    if (!item.first.IsScalar()) {
      report.error(at_line(item.first) + where + " has a key that is " + type_name(item.first) +
                   "; keys must be plain names");
      continue;
    }
    const std::string key = item.first.Scalar();
    if (seen[key]++ > 0) {
      std::string message = at_line(item.first);
      message += where;
      message += " key " + key + " appears more than once";
      report.error(message);
      continue;
    }
    entries.emplace_back(key, item.second);
  }
  return entries;
}

void parse_version(const YAML::Node& node, Manifest& manifest, const Reporter& report) {
  int version = 0;
  if (!node.IsScalar() || !YAML::convert<int>::decode(node, version)) {
    report.error(at_line(node) + "laneplan_map must be the integer format version " +
                 std::to_string(kSupportedVersion) + ", got " +
                 (node.IsScalar() ? "\"" + node.Scalar() + "\"" : std::string(type_name(node))));
    return;
  }
  manifest.version = version;
  if (version != kSupportedVersion) {
    report.error(at_line(node) + "unsupported map format version " + std::to_string(version) +
                 " (laneplan_map); this laneplan reads version " +
                 std::to_string(kSupportedVersion));
  }
}

// A string-valued key. Returns false (after reporting) when the node is not a scalar.
bool read_string(const YAML::Node& node, const std::string& key, std::string& out,
                 const Reporter& report) {
  if (!node.IsScalar()) {
    report.error(at_line(node) + key + " must be a string, got " + type_name(node));
    return false;
  }
  out = node.Scalar();
  return true;
}

void parse_connect(const YAML::Node& value, MapOptions& options, const Reporter& report) {
  const std::optional<ConnectMode> mode =
      value.IsScalar() ? parse_connect_mode(value.Scalar()) : std::nullopt;
  if (!mode) {
    report.error(at_line(value) + "parameter " + kConnectKey +
                 " must be geometry, nodes or both, got " +
                 (value.IsScalar() ? "\"" + value.Scalar() + "\"" : std::string(type_name(value))));
    return;
  }
  options.connect = *mode;
}

void parse_parameter(const std::string& key, const YAML::Node& value, MapOptions& options,
                     const Reporter& report) {
  if (key == kConnectKey) {
    parse_connect(value, options, report);
    return;
  }
  const MapParameterSpec* spec = find_spec(key);
  if (spec == nullptr) {
    report.error(at_line(value) + "unknown parameter " + key +
                 " (known parameters: " + known_parameter_keys() + ")");
    return;
  }
  double number = 0.0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, number)) {
    report.error(at_line(value) + "parameter " + key + " must be a number, got " +
                 (value.IsScalar() ? "\"" + value.Scalar() + "\"" : std::string(type_name(value))));
    return;
  }
  if (!in_range(*spec, number)) {
    report.error(at_line(value) + "parameter " + key + " = " + value.Scalar() +
                 " is out of range " + range_text(*spec));
    return;
  }
  options.*(spec->field) = number;
}

void parse_parameters(const YAML::Node& node, MapOptions& options, const Reporter& report) {
  if (node.IsNull()) return;  // "parameters:" with every line commented out
  if (!node.IsMap()) {
    report.error(at_line(node) + "parameters must be a mapping of key: value, got " +
                 type_name(node));
    return;
  }
  for (const auto& [key, value] : mapping_entries(node, "parameters", report)) {
    parse_parameter(key, value, options, report);
  }
}

void parse_top_level(const std::string& key, const YAML::Node& value, Manifest& manifest,
                     const Reporter& report) {
  if (key == "laneplan_map") {
    parse_version(value, manifest, report);
  } else if (key == "name") {
    if (!value.IsNull()) read_string(value, key, manifest.name, report);
  } else if (key == "semantic") {
    if (read_string(value, key, manifest.semantic, report) && manifest.semantic.empty()) {
      report.error(at_line(value) + "semantic must name the GeoJSON file, got an empty string");
    }
  } else if (key == "occupancy") {
    // An optional key left empty ("occupancy:") means no occupancy file.
    if (!value.IsNull()) read_string(value, key, manifest.occupancy, report);
  } else if (key == "parameters") {
    parse_parameters(value, manifest.parameters, report);
  }
}

void parse_root(const YAML::Node& root, Manifest& manifest, const Reporter& report) {
  if (!root.IsMap()) {
    report.error("a map manifest must be a YAML mapping (laneplan_map: 1, semantic: ...), got " +
                 std::string(type_name(root)));
    return;
  }
  bool has_version = false;
  bool has_semantic = false;
  for (const auto& [key, value] : mapping_entries(root, "manifest", report)) {
    if (!is_known_top_level(key)) {
      report.warning(at_line(value) + "unknown key " + key +
                     " is ignored (known keys: laneplan_map, name, semantic, occupancy, "
                     "parameters)");
      continue;
    }
    has_version |= key == "laneplan_map";
    has_semantic |= key == "semantic";
    parse_top_level(key, value, manifest, report);
  }
  if (!has_version) {
    report.error("missing required key laneplan_map (the format version, 1)");
  }
  if (!has_semantic) {
    report.error("missing required key semantic (the GeoJSON file of areas and lanes)");
  }
}

}  // namespace

Manifest parse_manifest(std::string_view text, const std::string& file, Diagnostics& diagnostics) {
  const Reporter report{file, diagnostics};
  Manifest manifest;
  try {
    const YAML::Node root = YAML::Load(std::string(text));
    parse_root(root, manifest, report);
  } catch (const YAML::Exception& e) {
    // Marks of syntax errors are 0-based like node marks.
    report.error("YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                 std::to_string(e.mark.column + 1) + ": " + e.msg);
  } catch (const std::exception& e) {
    report.error(std::string("cannot read the manifest: ") + e.what());
  }
  return manifest;
}

}  // namespace laneplan::io

namespace laneplan::io {

std::string set_map_parameter(MapOptions& options, const std::string& key,
                              const std::string& value) {
  Diagnostics diagnostics;
  const std::string file;
  const Reporter report{file, diagnostics};
  // A node without a source position, so messages carry no line number.
  parse_parameter(key, YAML::Node(value), options, report);
  return diagnostics.empty() ? std::string() : diagnostics.front().message;
}

}  // namespace laneplan::io
