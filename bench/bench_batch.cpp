// Batch planning throughput (docs/batch.md).
//
//   BM_PlanLoop               planner.plan(request) for 10^4 random demo-garage
//                             requests, one after the other, results kept
//   BM_PlanBatch/threads:T    plan_batch of the same 10^4 requests on T threads
//   BM_RunBatch/threads:T     run_batch (`laneplan batch` without the files): the
//                             10^4 requests as JSON lines in memory, parsed,
//                             planned and written as answer lines to a stream
//                             that counts and drops the bytes
//
// All use real (wall-clock) time: a batch's threads work while the calling one
// may wait. queries_per_s is the throughput, cpu_us_per_query the CPU time of all
// threads per query; the targets are plan_batch on 2
// threads >= 1.8 x plan_batch on 1, and plan_batch on 1 within 10 % of the loop.
// The requests are start/goal pairs drawn with sample_free_points (passages and
// parking areas, fixed seeds). No assertion on time: the figures are for people.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>
#include <streambuf>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_common.hpp"
#include "laneplan/batch.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace {

using laneplan::Map;
using laneplan::PlanRequest;

constexpr std::size_t kRequests = 10000;
constexpr std::uint64_t kStartSeed = 20240701;
constexpr std::uint64_t kGoalSeed = 20240702;

struct Scene {
  std::unique_ptr<laneplan::Planner> planner;
  std::vector<PlanRequest> requests;
  std::string lines;  ///< the requests as a request file
};

/// The demo garage (data/garage/garage.yaml, or the generator's when the file is
/// missing) and its 10^4 requests, built once.
const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    laneplan::MapData data;
    if (std::ifstream(laneplan::bench::kDemoManifest).good()) {
      data = laneplan::io::load_map(laneplan::bench::kDemoManifest);
    } else {
      data = laneplan::generate_garage(laneplan::GarageSpec{});
    }
    out.planner = std::make_unique<laneplan::Planner>(Map::build(std::move(data)));
    const Map& map = out.planner->map();
    laneplan::prepare_grids(map);
    const auto starts = laneplan::sample_free_points(map, kRequests, kStartSeed);
    const auto goals = laneplan::sample_free_points(map, kRequests, kGoalSeed);
    for (std::size_t i = 0; i < std::min(starts.size(), goals.size()); ++i) {
      PlanRequest r;
      r.start = {starts[i].x, starts[i].y, 0.0};
      r.goal = {goals[i].x, goals[i].y, 0.0};
      out.requests.push_back(r);
      out.lines +=
          nlohmann::json{
              {"id", i}, {"start", {starts[i].x, starts[i].y}}, {"goal", {goals[i].x, goals[i].y}}}
              .dump() +
          "\n";
    }
    return out;
  }();
  return s;
}

/// CPU time of the whole process (every thread), seconds.
double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// queries_per_s (wall clock) and cpu_us_per_query: the CPU time of all threads
/// per query, which shows what the threads cost on top of the work itself (and,
/// on a shared machine, whether a slow figure was the machine's).
void report(benchmark::State& state, std::size_t queries, double cpu_s) {
  const double total = static_cast<double>(queries) * static_cast<double>(state.iterations());
  state.counters["queries_per_s"] = benchmark::Counter(total, benchmark::Counter::kIsRate);
  state.counters["cpu_us_per_query"] = 1e6 * cpu_s / total;
}

void BM_PlanLoop(benchmark::State& state) {
  const Scene& s = scene();
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    std::vector<laneplan::PlanResult> results;
    results.reserve(s.requests.size());
    for (const PlanRequest& r : s.requests) results.push_back(s.planner->plan(r));
    benchmark::DoNotOptimize(results.data());
  }
  report(state, s.requests.size(), process_cpu_s() - cpu0);
}
BENCHMARK(BM_PlanLoop)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_PlanBatch(benchmark::State& state) {
  const Scene& s = scene();
  laneplan::BatchOptions options;
  options.threads = static_cast<int>(state.range(0));
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    const std::vector<laneplan::BatchAnswer> answers =
        laneplan::plan_batch(*s.planner, s.requests, options);
    benchmark::DoNotOptimize(answers.data());
  }
  report(state, s.requests.size(), process_cpu_s() - cpu0);
}
BENCHMARK(BM_PlanBatch)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

/// An output stream buffer that counts the bytes and keeps none.
class CountingBuffer : public std::streambuf {
 public:
  std::size_t bytes = 0;

 protected:
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) ++bytes;
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* /*s*/, std::streamsize n) override {
    bytes += static_cast<std::size_t>(n);
    return n;
  }
};

void BM_RunBatch(benchmark::State& state) {
  const Scene& s = scene();
  laneplan::BatchOptions options;
  options.threads = static_cast<int>(state.range(0));
  std::size_t bytes = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    std::istringstream in(s.lines);
    CountingBuffer buffer;
    std::ostream out(&buffer);
    const laneplan::BatchSummary summary = laneplan::run_batch(*s.planner, in, out, options);
    benchmark::DoNotOptimize(summary);
    bytes = buffer.bytes;
  }
  report(state, s.requests.size(), process_cpu_s() - cpu0);
  state.counters["answer_bytes_per_query"] =
      static_cast<double>(bytes) / static_cast<double>(s.requests.size());
}
BENCHMARK(BM_RunBatch)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
