// summarize(): the times of repeated plans (laneplan plan --repeat).
#include <algorithm>
#include <vector>

#include "laneplan/planner.hpp"

namespace laneplan {
namespace {

TimeSummary summary_of(std::vector<double> us) {
  TimeSummary t;
  if (us.empty()) return t;
  std::sort(us.begin(), us.end());
  const std::size_t n = us.size();
  t.min = us.front();
  t.max = us.back();
  t.median = n % 2 == 1 ? us[n / 2] : 0.5 * (us[n / 2 - 1] + us[n / 2]);
  return t;
}

TimeSummary summary_of(const std::vector<PlanTiming>& timings, double PlanTiming::*phase) {
  std::vector<double> us;
  us.reserve(timings.size());
  for (const PlanTiming& t : timings) us.push_back(t.*phase);
  return summary_of(std::move(us));
}

}  // namespace

RunTimes summarize(const std::vector<PlanTiming>& timings) {
  RunTimes r;
  r.runs = static_cast<int>(timings.size());
  r.total = summary_of(timings, &PlanTiming::total_us);
  r.mapping = summary_of(timings, &PlanTiming::mapping_us);
  r.search = summary_of(timings, &PlanTiming::search_us);
  r.path = summary_of(timings, &PlanTiming::path_us);
  return r;
}

}  // namespace laneplan
