#include "laneplan/error.hpp"

namespace laneplan {

std::string describe_feature(long feature_index, const std::string& feature_id) {
  if (feature_index < 0) return feature_id.empty() ? "" : "feature id \"" + feature_id + "\"";
  std::string out = "feature " + std::to_string(feature_index);
  if (!feature_id.empty()) out += " (id \"" + feature_id + "\")";
  return out;
}

namespace {
std::string compose(const std::string& file, long index, const std::string& id,
                    const std::string& message) {
  std::string out = file.empty() ? std::string("<memory>") : file;
  const std::string feature = describe_feature(index, id);
  if (!feature.empty()) out += ": " + feature;
  return out + ": " + message;
}
}  // namespace

MapError::MapError(std::string file, long feature_index, std::string feature_id,
                   std::string message)
    : Error(compose(file, feature_index, feature_id, message)),
      file_(std::move(file)),
      feature_index_(feature_index),
      feature_id_(std::move(feature_id)),
      message_(std::move(message)) {}

}  // namespace laneplan
