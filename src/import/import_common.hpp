// What both importers share: reporting, `--param` values, and turning area sets
// into map features.
#pragma once

#include <string>

#include "core/geometry.hpp"
#include "core/polygon_ops.hpp"
#include "laneplan/import.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map_data.hpp"

namespace laneplan::import::detail {

// The floor's polygon operations (core/polygon_ops.hpp, core/geometry.hpp),
// named here as well.
using laneplan::detail::area_of;
using laneplan::detail::AreaSet;
using laneplan::detail::centroid;
using laneplan::detail::clean_ring;
using laneplan::detail::corridor_ring;
using laneplan::detail::difference;
using laneplan::detail::disc_ring;
using laneplan::detail::inside;
using laneplan::detail::intersection;
using laneplan::detail::is_simple;
using laneplan::detail::join;
using laneplan::detail::split_pinches;
using laneplan::detail::union_minus;
using laneplan::detail::union_of;
using laneplan::detail::union_of_sets;

/// Adds diagnostics for one input file.
struct Reporter {
  std::string file;
  io::Diagnostics& diagnostics;

  void error(long index, const std::string& id, const std::string& message) const {
    diagnostics.push_back({io::Severity::kError, file, index, id, message});
  }
  void warning(long index, const std::string& id, const std::string& message) const {
    diagnostics.push_back({io::Severity::kWarning, file, index, id, message});
  }
};

/// Sets each KEY=VALUE on options; a bad key or value is an error of the file
/// "--param" naming the pair.
void apply_parameters(const ParameterList& parameters, MapOptions& options,
                      io::Diagnostics& diagnostics);

/// Appends one area feature per polygon of set, with ids `<prefix>-1`, `<prefix>-2`...
void add_areas(MapData& out, AreaKind kind, const std::string& prefix, const AreaSet& set);

/// The checks a map file gets on loading (simple polygons, holes inside, unique
/// ids), run on an importer's result so that it never writes a map that does not
/// load: each problem becomes an error of `file` saying the import made it.
void check_result(const MapData& data, const std::string& file, io::Diagnostics& diagnostics);

/// Reads an input file whole; on failure adds an error naming it ("cannot read
/// file: ...") and returns false.
bool read_input(const std::string& path, std::string& text, io::Diagnostics& diagnostics);

/// The file name without folders and the last extension ("maps/a.osm" -> "a").
std::string file_stem(const std::string& path);

}  // namespace laneplan::import::detail
