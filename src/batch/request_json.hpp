// Internals of the JSON-lines request format of `laneplan batch` (docs/batch.md):
// its limits and the bad_request answer line.
#pragma once

#include <cstddef>
#include <string>

namespace laneplan::detail {

/// A request line longer than this is refused unread. Unit: bytes (64 MiB).
inline constexpr std::size_t kMaxRequestLineBytes = std::size_t{64} << 20;
/// Most via points, closed lane ids, blocked polygons and vertices of one polygon
/// a request may have; a longer array is refused as soon as it grows past it.
inline constexpr std::size_t kMaxViaPoints = 10000;
inline constexpr std::size_t kMaxClosedLanes = 1000;
inline constexpr std::size_t kMaxBlockedPolygons = 1000;
inline constexpr std::size_t kMaxPolygonVertices = 1000;  // validate_blocked's limit
/// Deepest nesting of arrays and objects inside "id".
inline constexpr std::size_t kMaxIdDepth = 64;

/// {"id":<id_json>,"line":<line>,"status":"bad_request","message":<message>},
/// compact, without a line break. id_json must be JSON text ("null" when unknown).
std::string bad_request_line(const std::string& id_json, std::size_t line,
                             const std::string& message);

/// "the line is longer than 64 MiB (N bytes)".
std::string too_long_message(std::size_t bytes);

}  // namespace laneplan::detail
