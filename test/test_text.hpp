// Text helpers the unit tests share: diagnostics as one string, paths compared
// after normalisation, occurrences of a fragment.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "laneplan/io.hpp"

namespace laneplan::test {

/// Every diagnostic's formatted line, one a line.
inline std::string all_text(const io::Diagnostics& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) out += d.format() + "\n";
  return out;
}

/// True when the two paths name the same file once normalised.
inline bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  return fs::path(a).lexically_normal() == fs::path(b).lexically_normal();
}

/// How often `what` (not empty) occurs in `text`, counting overlapping ones.
inline std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace laneplan::test
