// Resource limits on map input (docs/design.md §2.5 "Input limits"): the numbers a
// file declares (its size, a raster's width x height, a grid implied by the map's
// bounds and grid_resolution) are checked against these BEFORE anything is
// allocated for them, so that a hostile or corrupt file is refused with a MapError
// instead of exhausting memory. One place for every limit; not installed.
#pragma once

#include <cstdint>
#include <string>

namespace laneplan::io::limits {

/// The memory ceiling: no single allocation that a file's numbers declare may
/// exceed 4 GiB.
inline constexpr std::uint64_t kMaxAllocationBytes = std::uint64_t{1} << 32;

/// A file read whole is one allocation of its size (raster images, the importers'
/// inputs): at most the ceiling.
inline constexpr std::uint64_t kMaxFileBytes = kMaxAllocationBytes;

/// A Nav2 route graph or an OSM XML file is parsed whole into a document tree of
/// 8 to 12 times its text (146 MB of GeoJSON as one tree: 1.8 GB peak; the semantic
/// reader takes a feature at a time: 0.54 GB), so a document is held to 1/16 of the
/// ceiling, 256 MiB, about 1.7 million features.
inline constexpr std::uint64_t kMaxDocumentBytes = kMaxAllocationBytes / 16;

/// The manifest and the map_server YAML are a handful of lines; yaml-cpp builds a
/// node per scalar, so anything beyond 1 MiB is not one of them.
inline constexpr std::uint64_t kMaxYamlBytes = std::uint64_t{1} << 20;

/// Bytes per cell of the widest array kept per raster cell (the grid search's
/// 8-byte cost and 4-byte parent, the 2-byte potential, the 1-byte static layer).
inline constexpr std::uint64_t kBytesPerCell = 16;

/// Cells of a dense raster: an image, one potential map. 2^28 cells x 16 bytes =
/// the 4 GiB ceiling (an 819 m square at 5 cm).
inline constexpr std::uint64_t kMaxRasterCells = kMaxAllocationBytes / kBytesPerCell;

/// The tiled rasters (static layer, fallback grid, its searches) hold only the
/// tiles near passable areas (src/io/grid_limits.hpp): 8 bytes a cell for the
/// widest of them (a wide fallback search's 64-bit costs), 16 bytes a tile of index
/// (a pointer and a uniform value). Their box is limited by the grid searches'
/// 32-bit cell indices alone.
inline constexpr std::uint64_t kTiledBytesPerCell = 8;
inline constexpr std::uint64_t kTileIndexBytes = 16;
inline constexpr std::uint64_t kMaxGridCells = (std::uint64_t{1} << 31) - 1;

/// |x|, |y| of any coordinate or origin, in metres: room for UTM northings
/// (< 1e7 m) and EPSG:3857 (|c| <= 2.0037e7 m). Larger values are a unit mistake
/// (millimetres, a wrong origin), not a map. Far from the origin a double still
/// resolves 4e-9 m, far below the geometry tolerance (docs/design.md §3.15).
inline constexpr double kMaxCoordinate = 2.1e7;
/// kMaxCoordinate as messages write it.
inline constexpr const char* kMaxCoordinateText = "2.1e7";

/// "268435456 (2^28)": a count with its power of two when it is one, for messages.
inline std::string power_text(std::uint64_t value) {
  std::string out = std::to_string(value);
  for (int k = 1; k < 64; ++k) {
    if (value == std::uint64_t{1} << k) return out + " (2^" + std::to_string(k) + ")";
  }
  return out;
}

/// "4 GiB", "256 MiB", "1 MiB" (a whole number of them) or "N bytes", for messages.
inline std::string bytes_text(std::uint64_t bytes) {
  static const char* const kUnits[] = {"GiB", "MiB", "KiB"};
  for (int i = 0; i < 3; ++i) {
    const std::uint64_t unit = std::uint64_t{1} << (30 - 10 * i);
    if (bytes >= unit && bytes % unit == 0) {
      return std::to_string(bytes / unit) + " " + kUnits[i];
    }
  }
  return std::to_string(bytes) + " bytes";
}

}  // namespace laneplan::io::limits
