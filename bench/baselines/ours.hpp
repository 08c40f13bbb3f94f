// "Ours": laneplan::Planner with its default options, behind the interface of the
// comparison.
#pragma once

#include <memory>

#include "baselines/common.hpp"
#include "laneplan/planner.hpp"

namespace laneplan::baselines {

class OursPlanner : public BaselinePlanner {
 public:
  explicit OursPlanner(std::shared_ptr<const Map> map, PlannerOptions options = {});
  const char* name() const override { return "ours"; }
  PlanOutput plan(const Pose2& start, const Pose2& goal) override;
  /// The library's own result of the last query (case, message, timings).
  const PlanResult& last() const { return last_; }

 private:
  Planner planner_;
  PlanResult last_;
};

/// The comparison's status of a laneplan::PlanStatus.
Status status_of(PlanStatus status);

}  // namespace laneplan::baselines
