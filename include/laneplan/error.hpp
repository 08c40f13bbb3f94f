// The exceptions laneplan throws: one base, and MapError for bad map input.
// Expected planning failures are not exceptions (see PlanStatus).
#pragma once

#include <stdexcept>
#include <string>

namespace laneplan {

/// Base of every exception laneplan throws (bad maps and misuse only).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad map input. what() is "file:feature: message"; the parts are kept apart.
class MapError : public Error {
 public:
  /// feature_index < 0 means the problem is not tied to one feature.
  MapError(std::string file, long feature_index, std::string feature_id, std::string message);

  const std::string& file() const { return file_; }
  long feature_index() const { return feature_index_; }
  const std::string& feature_id() const { return feature_id_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  long feature_index_;
  std::string feature_id_;
  std::string message_;
};

/// Misuse of the API (bad options, bad arguments).
class UsageError : public Error {
 public:
  using Error::Error;
};

/// "feature 12 (id \"L3\")", "feature 12", or "" when index < 0.
std::string describe_feature(long feature_index, const std::string& feature_id);

}  // namespace laneplan
