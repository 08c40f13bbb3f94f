// plan_batch and run_batch: many queries on a pool of threads (docs/batch.md).
//
// Both share one loop (parallel_for): the threads, the calling one among them,
// take the next index from an atomic counter and store their answer at that
// index, so answers keep the order of the requests whatever thread planned them;
// the calling thread also reports progress. Nothing escapes a worker: every
// exception becomes the answer of its request. run_batch gives each worker the
// whole of a line (parse, plan, format), so reading and writing are all that
// stay on the calling thread alone.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <functional>
#include <istream>
#include <mutex>
#include <ostream>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "batch/request_json.hpp"
#include "laneplan/batch.hpp"
#include "laneplan/error.hpp"
#include "laneplan/plan_output.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {
namespace {

constexpr int kMaxThreads = 256;
/// A chunk of run_batch: at most this many requests or this many bytes of them.
constexpr std::size_t kChunkLines = 2048;
constexpr std::size_t kChunkBytes = std::size_t{64} << 20;
constexpr auto kProgressPeriod = std::chrono::milliseconds(500);

int resolve_threads(int threads) {
  if (threads < 0 || threads > kMaxThreads) {
    throw UsageError("BatchOptions::threads " + std::to_string(threads) +
                     " is out of range [0, 256] (0: one per core)");
  }
  if (threads > 0) return threads;
  return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

/// Runs task(i) for every i in [0, n) on `threads` threads, the calling thread
/// being one of them, and returns when all are done. task must not throw (what it
/// throws is dropped). The calling thread calls progress(done) (when set) about
/// every kProgressPeriod: between its own tasks, then while it waits for the
/// others' last ones. If progress throws, every thread stops after its current
/// task and the exception is rethrown once they have ended.
///
/// Why the calling thread works too: with one thread, a batch then runs exactly
/// as a loop over plan() would, and the results' memory comes from the calling
/// thread's malloc arena, which keeps it from one batch to the next; glibc hands
/// the heaps of a thread's arena back to the system once they are free, so a
/// batch planned on a new thread pays page faults for all its results again.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& task,
                  const std::function<void(std::size_t)>& progress) {
  if (n == 0) return;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished;
  // One task; false when none is left.
  const auto step = [&]() noexcept {
    if (stop.load(std::memory_order_relaxed)) return false;
    const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
    if (i >= n) return false;
    try {
      task(i);
    } catch (...) {  // NOLINT(bugprone-empty-catch): task reports its own failures
    }
    if (done.fetch_add(1, std::memory_order_acq_rel) + 1 == n) {
      const std::lock_guard<std::mutex> lock(mutex);
      finished.notify_all();
    }
    return true;
  };
  std::vector<std::thread> helpers;
  const std::size_t wanted = std::min<std::size_t>(static_cast<std::size_t>(threads), n) - 1;
  helpers.reserve(wanted);
  try {
    while (helpers.size() < wanted) {
      helpers.emplace_back([&step] {
        while (step()) {
        }
      });
    }
  } catch (const std::system_error&) {
    // No more threads to be had: the ones there do the work.
  }
  const auto join = [&helpers] {
    for (std::thread& t : helpers) t.join();
  };
  try {
    auto last = std::chrono::steady_clock::now();
    while (step()) {
      if (progress && std::chrono::steady_clock::now() - last >= kProgressPeriod) {
        progress(done.load());
        last = std::chrono::steady_clock::now();
      }
    }
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, kProgressPeriod, [&] { return done.load() == n; })) {
      if (!progress) continue;
      lock.unlock();
      progress(done.load());
      lock.lock();
    }
  } catch (...) {
    stop.store(true);
    join();
    throw;
  }
  join();
}

/// planner.plan(request), or why it was refused. Never throws.
BatchAnswer answer(const Planner& planner, const PlanRequest& request) noexcept {
  BatchAnswer a;
  try {
    try {
      a.result = planner.plan(request);
    } catch (const UsageError& e) {
      a.refused = true;
      a.message = e.what();
    } catch (const std::exception& e) {
      a.refused = true;
      a.message = std::string("internal error: ") + e.what();
    } catch (...) {
      a.refused = true;
      a.message = "internal error: unknown exception";
    }
  } catch (...) {  // NOLINT(bugprone-empty-catch): out of memory for the message itself
    a.refused = true;
  }
  return a;
}

// --- run_batch --------------------------------------------------------------------------

/// Reads lines from a stream buffer, a block at a time. A line longer than
/// kMaxRequestLineBytes is read through to its end but not kept.
class LineReader {
 public:
  explicit LineReader(std::istream& in) : in_(in), buffer_(std::size_t{1} << 16) {}

  /// The next line without its '\n' into text (empty when the line is too long;
  /// `bytes` is its length either way); false at the end of the input.
  bool next(std::string& text, std::size_t& bytes) {
    text.clear();
    bytes = 0;
    bool any = false;
    for (;;) {
      if (pos_ == end_ && !fill()) return any;
      any = true;
      const char* begin = buffer_.data() + pos_;
      const auto* newline = static_cast<const char*>(std::memchr(begin, '\n', end_ - pos_));
      const std::size_t take = newline != nullptr ? newline - begin : end_ - pos_;
      bytes += take;
      if (bytes <= detail::kMaxRequestLineBytes) {
        text.append(begin, take);
      } else if (!text.empty()) {
        std::string().swap(text);
      }
      pos_ += take;
      if (newline != nullptr) {
        ++pos_;
        return true;
      }
    }
  }

 private:
  bool fill() {
    std::streambuf* buf = in_.rdbuf();
    if (buf == nullptr) return false;
    const std::streamsize got =
        buf->sgetn(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    pos_ = 0;
    end_ = got > 0 ? static_cast<std::size_t>(got) : 0;
    // Like a read that reached the end (unless that would throw: the caller asked
    // for exceptions on eof, and the end of the requests is no error here).
    if (end_ == 0 && (in_.exceptions() & std::ios::eofbit) == 0) in_.setstate(std::ios::eofbit);
    return end_ > 0;
  }

  std::istream& in_;
  std::vector<char> buffer_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
};

/// JSON whitespace only (or nothing).
bool blank(const std::string& line) {
  return line.find_first_not_of(" \t\r\n") == std::string::npos;
}

/// One non-blank line of a chunk and, once a worker is done with it, its answer.
struct Item {
  std::size_t line = 0;   ///< 1-based line number in the input
  std::size_t bytes = 0;  ///< the line's length
  std::string text;       ///< the line (emptied once parsed)
  std::string answer;     ///< the answer line, without '\n'
  enum class Kind : std::uint8_t { kBad, kOk, kOther } kind = Kind::kBad;
};

/// Parse, plan and format one line. Never throws.
void answer_line(const Planner& planner, Item& item) noexcept {
  try {
    if (item.bytes > detail::kMaxRequestLineBytes) {
      item.answer =
          detail::bad_request_line("null", item.line, detail::too_long_message(item.bytes));
      return;
    }
    RequestLine request;
    const std::string error = parse_request_line(item.text, request);
    std::string().swap(item.text);
    if (!error.empty()) {
      item.answer = detail::bad_request_line(request.id_json, item.line, error);
      return;
    }
    const BatchAnswer a = answer(planner, request.request);
    if (a.refused) {
      item.answer = detail::bad_request_line(request.id_json, item.line, a.message);
      return;
    }
    try {
      item.answer = plan_to_json_line(planner.map(), a.result, request.id_json);
      item.kind = a.result.ok() ? Item::Kind::kOk : Item::Kind::kOther;
    } catch (const std::exception& e) {
      item.answer = detail::bad_request_line(request.id_json, item.line,
                                             std::string("internal error: ") + e.what());
    }
  } catch (...) {
    item.kind = Item::Kind::kBad;
    item.answer = "{\"id\":null,\"line\":" + std::to_string(item.line) +
                  ",\"status\":\"bad_request\",\"message\":\"internal error\"}";
  }
}

/// Reads the next chunk of non-blank lines (or too long ones); line counts every
/// line read, blank ones too. Empty at the end of the input.
void read_chunk(LineReader& reader, std::size_t& line, std::vector<Item>& chunk) {
  chunk.clear();
  std::size_t bytes = 0;
  std::string text;
  std::size_t length = 0;
  while (chunk.size() < kChunkLines && bytes < kChunkBytes && reader.next(text, length)) {
    ++line;
    if (length <= detail::kMaxRequestLineBytes && blank(text)) continue;
    Item item;
    item.line = line;
    item.bytes = length;
    item.text = std::move(text);
    bytes += length <= detail::kMaxRequestLineBytes ? length : 0;
    chunk.push_back(std::move(item));
  }
}

}  // namespace

std::vector<BatchAnswer> plan_batch(const Planner& planner,
                                    const std::vector<PlanRequest>& requests,
                                    const BatchOptions& options) {
  const int threads = resolve_threads(options.threads);
  const std::size_t n = requests.size();
  std::vector<BatchAnswer> answers(n);
  std::function<void(std::size_t)> progress;
  if (options.progress) progress = [&](std::size_t done) { options.progress(done, n); };
  parallel_for(
      n, threads, [&](std::size_t i) { answers[i] = answer(planner, requests[i]); }, progress);
  if (options.progress) options.progress(n, n);
  return answers;
}

BatchSummary run_batch(const Planner& planner, std::istream& in, std::ostream& out,
                       const BatchOptions& options) {
  const int threads = resolve_threads(options.threads);
  LineReader reader(in);
  BatchSummary summary;
  std::size_t line = 0;
  std::size_t answered = 0;
  std::vector<Item> chunk;
  std::function<void(std::size_t)> progress;
  if (options.progress) {
    progress = [&](std::size_t done) { options.progress(answered + done, summary.lines); };
  }
  for (;;) {
    read_chunk(reader, line, chunk);
    if (chunk.empty()) break;
    summary.lines += chunk.size();
    parallel_for(
        chunk.size(), threads, [&](std::size_t i) { answer_line(planner, chunk[i]); }, progress);
    for (const Item& item : chunk) {
      out.write(item.answer.data(), static_cast<std::streamsize>(item.answer.size()));
      out.put('\n');
      summary.bad_requests += item.kind == Item::Kind::kBad ? 1 : 0;
      summary.planned_ok += item.kind == Item::Kind::kOk ? 1 : 0;
    }
    if (!out) throw Error("run_batch: writing an answer line failed");
    answered += chunk.size();
    if (options.progress) options.progress(answered, summary.lines);
  }
  if (in.bad()) throw Error("run_batch: reading a request line failed");
  out.flush();
  if (!out) throw Error("run_batch: writing an answer line failed");
  return summary;
}

}  // namespace laneplan
