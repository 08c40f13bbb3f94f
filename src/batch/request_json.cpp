// parse_request_line: one line of a `laneplan batch` request file (docs/batch.md).
//
// The line is read by nlohmann's SAX parser straight into the PlanRequest: no
// JSON tree is built, so memory is the request's own, and every limit (64 MiB a
// line, 10000 via points, 1000 closed ids, 1000 polygons of at most 1000
// vertices, "id" nested at most 64 deep) is enforced while reading, before a
// longer array costs anything. The first problem found is the message; reading
// goes on past it (skipping, without storing, the member it is in) only so that
// an "id" later in the line is still known for the answer.
#include "batch/request_json.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "laneplan/batch.hpp"
#include "laneplan/error.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {
namespace detail {
namespace {

using PlainJson = nlohmann::json;

std::string dump(const PlainJson& j) {
  return j.dump(-1, ' ', false, PlainJson::error_handler_t::replace);
}

}  // namespace

std::string bad_request_line(const std::string& id_json, std::size_t line,
                             const std::string& message) {
  return "{\"id\":" + id_json + ",\"line\":" + std::to_string(line) +
         ",\"status\":\"bad_request\",\"message\":" + dump(PlainJson(message)) + "}";
}

std::string too_long_message(std::size_t bytes) {
  return "the line is longer than 64 MiB (" + std::to_string(bytes) + " bytes)";
}

}  // namespace detail

namespace {

using detail::dump;
using detail::PlainJson;

constexpr const char* kPoseShape = ": expected [x, y] or [x, y, theta] of finite numbers";
constexpr const char* kVertexShape = ": expected [x, y] of finite numbers";
constexpr const char* kNotObject =
    "expected a JSON object such as {\"id\": 1, \"start\": [x, y], \"goal\": [x, y]}";
constexpr const char* kKnownMembers = "a request has id, start, goal, via, close, block";
/// Longest piece of a key or of the text a syntax error quotes in a message.
constexpr std::size_t kQuoteBytes = 40;

enum class Member : std::uint8_t { kId, kStart, kGoal, kVia, kClose, kBlock, kUnknown, kSkip };

Member member_of(const std::string& key) {
  if (key == "id") return Member::kId;
  if (key == "start") return Member::kStart;
  if (key == "goal") return Member::kGoal;
  if (key == "via") return Member::kVia;
  if (key == "close") return Member::kClose;
  if (key == "block") return Member::kBlock;
  return Member::kUnknown;
}

/// What an open array or object is.
enum class Role : std::uint8_t {
  kRoot,       ///< the request object
  kPose,       ///< start, goal or one via point: [x, y] or [x, y, theta]
  kViaList,    ///< "via"
  kCloseList,  ///< "close"
  kBlockList,  ///< "block"
  kPolygon,    ///< one polygon of "block"
  kVertex,     ///< one [x, y] of a polygon
  kId,         ///< an array or object inside "id"
};

struct ReaderFrame {
  Role role = Role::kRoot;
  Member member = Member::kSkip;  ///< for kPose: kStart, kGoal or kVia
  bool array = false;             ///< for kId: array (else object)
  std::size_t count = 0;          ///< elements (members for kId objects) so far
  std::array<double, 3> v{};      ///< kPose, kVertex: the numbers so far
};

/// A key as a message quotes it: JSON-escaped, at most kQuoteBytes of it.
std::string quote_key(const std::string& key) {
  if (key.size() <= kQuoteBytes) return dump(PlainJson(key));
  return dump(PlainJson(key.substr(0, kQuoteBytes) + "..."));
}

/// nlohmann's parse error without its "[json.exception...] " prefix and "line 1"
/// (one request is one line), the text it quotes cut to kQuoteBytes.
std::string syntax_message(const std::string& what) {
  std::string w = what;
  const std::size_t tag = w.find("] ");
  if (w.rfind("[json.exception", 0) == 0 && tag != std::string::npos) w.erase(0, tag + 2);
  const std::string line1 = "at line 1, column ";
  const std::size_t at = w.find(line1);
  if (at != std::string::npos) w.replace(at, line1.size(), "at column ");
  const std::string read = "; last read: '";
  const std::size_t from = w.find(read);
  if (from != std::string::npos) {
    const std::size_t begin = from + read.size();
    std::size_t end = w.rfind("'; expected");
    if (end == std::string::npos || end < begin) end = w.size() - (w.back() == '\'' ? 1 : 0);
    if (end > begin && end - begin > kQuoteBytes) {
      w = w.substr(0, begin + kQuoteBytes) + "..." + w.substr(end);
    }
  }
  return "invalid JSON: " + w;
}

/// The SAX handler that fills a RequestLine (nlohmann::json::sax_parse).
class RequestReader {
 public:
  using number_integer_t = PlainJson::number_integer_t;
  using number_unsigned_t = PlainJson::number_unsigned_t;
  using number_float_t = PlainJson::number_float_t;
  using string_t = PlainJson::string_t;
  using binary_t = PlainJson::binary_t;

  explicit RequestReader(RequestLine& out) : out_(out) {}

  bool null() { return scalar(PlainJson(nullptr)); }
  bool boolean(bool value) { return scalar(PlainJson(value)); }
  bool number_integer(number_integer_t value) { return scalar(PlainJson(value)); }
  bool number_unsigned(number_unsigned_t value) { return scalar(PlainJson(value)); }
  bool number_float(number_float_t value, const string_t& /*text*/) {
    return scalar(PlainJson(value));
  }
  bool string(string_t& value) { return scalar(PlainJson(std::move(value))); }
  bool binary(binary_t& /*value*/) { return scalar(PlainJson()); }  // never in JSON text
  bool start_object(std::size_t /*size*/) { return open(false); }
  bool start_array(std::size_t /*size*/) { return open(true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(string_t& key);
  bool parse_error(std::size_t /*position*/, const std::string& /*token*/,
                   const nlohmann::detail::exception& e);

  /// "" or the first problem; checks what only the whole line can tell.
  std::string finish();

 private:
  bool scalar(PlainJson&& value);
  bool open(bool array);
  bool close();
  void open_member(bool array);
  void member_scalar();
  void element_scalar(ReaderFrame& top, PlainJson&& value);
  void open_element(ReaderFrame& top, bool array);
  void close_pose(const ReaderFrame& pose);
  void id_open(bool array);
  void id_value(const std::string& text);
  void id_close(const ReaderFrame& closed);

  /// Keeps the first problem; what is still open above the request object is
  /// skipped from here on (nothing of it is stored).
  void fail(const std::string& message) {
    if (error_.empty()) error_ = message;
    if (!stack_.empty()) {
      skip_ += stack_.size() - 1;
      stack_.resize(1);
    }
    id_text_.clear();
    id_depth_ = 0;
  }

  /// Where the reading is: "goal", "via[2]", "block[1][0]", "id", ... ("" between
  /// members).
  std::string where() const;

  /// "start", "goal" or "via[i]"; for a via point, the via list is
  /// depth_below_top frames below the top of the stack.
  std::string pose_label(Member member, std::size_t depth_below_top) const {
    if (member == Member::kStart) return "start";
    if (member == Member::kGoal) return "goal";
    const ReaderFrame& list = stack_[stack_.size() - 1 - depth_below_top];
    return "via[" + std::to_string(list.count - 1) + "]";
  }
  /// "block[i]" of the polygon being read; with its vertex, "block[i][j]".
  std::string polygon_label(std::size_t depth_below_top) const {
    const ReaderFrame& list = stack_[stack_.size() - 1 - depth_below_top];
    return "block[" + std::to_string(list.count - 1) + "]";
  }

  RequestLine& out_;
  std::vector<ReaderFrame> stack_;  ///< open arrays and objects read, the request first
  std::size_t skip_ = 0;            ///< open arrays and objects being skipped
  Member pending_ = Member::kSkip;  ///< the member whose value comes next
  std::array<bool, 6> seen_{};      ///< id .. block
  bool done_ = false;               ///< the request object was closed
  std::string member_;              ///< the member being read, as its key says
  std::string id_text_;             ///< "id" as compact JSON, while read
  std::size_t id_depth_ = 0;
  std::string error_;
};

bool RequestReader::key(string_t& key) {
  if (skip_ > 0) return true;
  ReaderFrame& top = stack_.back();  // a key is always inside an object
  if (top.role == Role::kId) {
    if (top.count++ > 0) id_text_ += ',';
    id_text_ += dump(PlainJson(key)) + ":";
    return true;
  }
  const Member m = member_of(key);
  pending_ = m;
  member_ = key.size() <= kQuoteBytes ? key : key.substr(0, kQuoteBytes) + "...";
  if (!error_.empty() && m != Member::kId) {
    pending_ = Member::kSkip;  // only the id matters once the line is bad
  } else if (m == Member::kUnknown) {
    fail(quote_key(key) + ": unknown member (" + kKnownMembers + ")");
    pending_ = Member::kSkip;
  } else if (seen_[static_cast<std::size_t>(m)]) {
    fail(quote_key(key) + ": duplicate member");
    pending_ = Member::kSkip;
  }
  if (m != Member::kUnknown) seen_[static_cast<std::size_t>(m)] = true;
  return true;
}

bool RequestReader::parse_error(std::size_t /*position*/, const std::string& /*token*/,
                                const nlohmann::detail::exception& e) {
  // A syntax error wins over a problem found before it. A number too large for a
  // double (1e999) is one too for nlohmann; in a point it is a point not of finite
  // numbers.
  const std::string here = where();
  const bool overflow = e.id == 406;
  const Role role = stack_.size() > 1 && skip_ == 0 ? stack_.back().role : Role::kRoot;
  if (overflow && role == Role::kPose) {
    error_ = here + kPoseShape;
  } else if (overflow && role == Role::kVertex) {
    error_ = here + kVertexShape;
  } else {
    error_ = (here.empty() ? "" : here + ": ") + syntax_message(e.what());
  }
  return false;
}

std::string RequestReader::where() const {
  if (stack_.size() <= 1 || skip_ > 0) return stack_.empty() ? "" : member_;
  const ReaderFrame& list = stack_[1];
  switch (list.role) {
    case Role::kPose:
      return pose_label(list.member, 0);
    case Role::kViaList:
      return stack_.size() > 2 ? pose_label(Member::kVia, stack_.size() - 2) : "via";
    case Role::kBlockList:
      if (stack_.size() == 2) return "block";
      if (stack_.size() == 3) return polygon_label(1);
      return polygon_label(2) + "[" + std::to_string(stack_[2].count - 1) + "]";
    default:
      return member_;  // close, id
  }
}

bool RequestReader::scalar(PlainJson&& value) {
  if (skip_ > 0) return true;
  if (stack_.empty()) {
    fail(kNotObject);
    return true;
  }
  ReaderFrame& top = stack_.back();
  if (top.role == Role::kRoot) {
    if (pending_ == Member::kId) {
      out_.id_json = dump(value);
      pending_ = Member::kSkip;
      member_.clear();
      return true;
    }
    member_scalar();
    member_.clear();
  } else if (top.role == Role::kId) {
    id_value(dump(value));
  } else {
    element_scalar(top, std::move(value));
  }
  return true;
}

/// A number, string, true, false or null as the value of a request member.
void RequestReader::member_scalar() {
  const Member m = pending_;
  pending_ = Member::kSkip;
  switch (m) {
    case Member::kStart:
      fail(std::string("start") + kPoseShape);
      break;
    case Member::kGoal:
      fail(std::string("goal") + kPoseShape);
      break;
    case Member::kVia:
      fail("via: expected an array of [x, y] or [x, y, theta] points");
      break;
    case Member::kClose:
      fail("close: expected an array of lane id strings");
      break;
    case Member::kBlock:
      fail("block: expected an array of polygons, each an array of [x, y] points");
      break;
    default:
      break;  // an unknown or skipped member: already reported
  }
}

bool is_finite_number(const PlainJson& value) {
  return value.is_number() && std::isfinite(value.get<double>());
}

/// A number, string, true, false or null inside via, close, block or a point.
void RequestReader::element_scalar(ReaderFrame& top, PlainJson&& value) {
  switch (top.role) {
    case Role::kPose:
      if (top.count >= 3 || !is_finite_number(value))
        return fail(pose_label(top.member, 1) + kPoseShape);
      top.v[top.count++] = value.get<double>();
      return;
    case Role::kVertex:
      if (top.count >= 2 || !is_finite_number(value)) {
        return fail(polygon_label(2) + "[" + std::to_string(stack_[stack_.size() - 2].count - 1) +
                    "]" + kVertexShape);
      }
      top.v[top.count++] = value.get<double>();
      return;
    case Role::kViaList:
      if (++top.count > detail::kMaxViaPoints) return fail("via: more than 10000 via points");
      return fail("via[" + std::to_string(top.count - 1) + "]" + kPoseShape);
    case Role::kCloseList:
      if (++top.count > detail::kMaxClosedLanes) return fail("close: more than 1000 lane ids");
      if (!value.is_string()) {
        return fail("close[" + std::to_string(top.count - 1) + "]: expected a lane id string");
      }
      out_.request.closed_lanes.push_back(std::move(value.get_ref<std::string&>()));
      return;
    case Role::kBlockList:
      if (++top.count > detail::kMaxBlockedPolygons) return fail("block: more than 1000 polygons");
      return fail(polygon_label(0) + ": expected an array of [x, y] points");
    case Role::kPolygon:
      if (++top.count > detail::kMaxPolygonVertices) {
        return fail(polygon_label(1) + ": more than 1000 points");
      }
      return fail(polygon_label(1) + "[" + std::to_string(top.count - 1) + "]" + kVertexShape);
    default:
      return;
  }
}

bool RequestReader::open(bool array) {
  if (skip_ > 0) {
    ++skip_;
    return true;
  }
  if (stack_.empty()) {
    if (array) {
      fail(kNotObject);
      ++skip_;
    } else {
      stack_.push_back(ReaderFrame{});
    }
    return true;
  }
  ReaderFrame& top = stack_.back();
  if (top.role == Role::kRoot) {
    open_member(array);
  } else if (top.role == Role::kId) {
    id_open(array);
  } else {
    open_element(top, array);
  }
  return true;
}

/// An array or object as the value of a request member.
void RequestReader::open_member(bool array) {
  const Member m = pending_;
  pending_ = Member::kSkip;
  ReaderFrame frame;
  frame.member = m;
  switch (m) {
    case Member::kId:
      id_open(array);
      return;
    case Member::kStart:
    case Member::kGoal:
      frame.role = Role::kPose;
      break;
    case Member::kVia:
      frame.role = Role::kViaList;
      break;
    case Member::kClose:
      frame.role = Role::kCloseList;
      break;
    case Member::kBlock:
      frame.role = Role::kBlockList;
      break;
    default:
      ++skip_;  // an unknown or skipped member: already reported
      return;
  }
  if (array) {
    stack_.push_back(frame);
    return;
  }
  pending_ = m;
  member_scalar();  // an object where an array belongs: the same message
  ++skip_;
}

/// An array or object inside via, close, block or a point.
void RequestReader::open_element(ReaderFrame& top, bool array) {
  ReaderFrame frame;
  if (top.role == Role::kViaList) {
    if (++top.count > detail::kMaxViaPoints) {
      fail("via: more than 10000 via points");
    } else if (array) {
      frame.role = Role::kPose;
      frame.member = Member::kVia;
      stack_.push_back(frame);
      return;
    } else {
      fail("via[" + std::to_string(top.count - 1) + "]" + kPoseShape);
    }
  } else if (top.role == Role::kBlockList) {
    if (++top.count > detail::kMaxBlockedPolygons) {
      fail("block: more than 1000 polygons");
    } else if (array) {
      frame.role = Role::kPolygon;
      stack_.push_back(frame);
      out_.request.blocked.emplace_back();
      return;
    } else {
      fail(polygon_label(0) + ": expected an array of [x, y] points");
    }
  } else if (top.role == Role::kPolygon) {
    if (++top.count > detail::kMaxPolygonVertices) {
      fail(polygon_label(1) + ": more than 1000 points");
    } else if (array) {
      frame.role = Role::kVertex;
      stack_.push_back(frame);
      return;
    } else {
      fail(polygon_label(1) + "[" + std::to_string(top.count - 1) + "]" + kVertexShape);
    }
  } else if (top.role == Role::kCloseList) {
    fail(++top.count > detail::kMaxClosedLanes
             ? std::string("close: more than 1000 lane ids")
             : "close[" + std::to_string(top.count - 1) + "]: expected a lane id string");
  } else if (top.role == Role::kPose) {
    fail(pose_label(top.member, 1) + kPoseShape);
  } else {  // kVertex
    fail(polygon_label(2) + "[" + std::to_string(stack_[stack_.size() - 2].count - 1) + "]" +
         kVertexShape);
  }
  ++skip_;  // the array or object just opened
}

bool RequestReader::close() {
  if (skip_ > 0) {
    if (--skip_ == 0 && stack_.size() == 1) member_.clear();
    return true;
  }
  const ReaderFrame frame = stack_.back();
  stack_.pop_back();
  if (stack_.size() == 1) member_.clear();  // a member's value is read
  switch (frame.role) {
    case Role::kRoot:
      done_ = true;
      break;
    case Role::kPose:
      close_pose(frame);
      break;
    case Role::kVertex:
      if (frame.count < 2) {
        fail(polygon_label(1) + "[" + std::to_string(stack_.back().count - 1) + "]" + kVertexShape);
      } else {
        out_.request.blocked.back().push_back({frame.v[0], frame.v[1]});
      }
      break;
    case Role::kPolygon:
      if (frame.count < 3) {
        fail(polygon_label(0) + ": a polygon needs at least 3 points, got " +
             std::to_string(frame.count));
      }
      break;
    case Role::kId:
      id_close(frame);
      break;
    default:
      break;  // via, close, block: their elements are checked one by one
  }
  return true;
}

void RequestReader::close_pose(const ReaderFrame& pose) {
  if (pose.count < 2) return fail(pose_label(pose.member, 0) + kPoseShape);
  const Pose2 p{pose.v[0], pose.v[1], pose.count == 3 ? pose.v[2] : 0.0};
  if (pose.member == Member::kStart) {
    out_.request.start = p;
    out_.request.start_heading = pose.count == 3;
  } else if (pose.member == Member::kGoal) {
    out_.request.goal = p;
    out_.request.goal_heading = pose.count == 3;
  } else {
    out_.request.via.push_back(p);
  }
}

void RequestReader::id_open(bool array) {
  if (id_depth_ >= detail::kMaxIdDepth) {
    fail("id: nested deeper than 64 levels");
    ++skip_;
    return;
  }
  id_value(array ? "[" : "{");
  ++id_depth_;
  ReaderFrame frame;
  frame.role = Role::kId;
  frame.array = array;
  stack_.push_back(frame);
}

/// Appends a value (or the opening bracket of one) to the id's text.
void RequestReader::id_value(const std::string& text) {
  ReaderFrame& top = stack_.back();
  if (top.role == Role::kId && top.array && top.count++ > 0) id_text_ += ',';
  id_text_ += text;
}

void RequestReader::id_close(const ReaderFrame& closed) {
  id_text_ += closed.array ? ']' : '}';
  if (--id_depth_ == 0) {
    out_.id_json = std::move(id_text_);
    id_text_.clear();
  }
}

std::string RequestReader::finish() {
  if (error_.empty() && !done_) error_ = "invalid JSON: the request object is not closed";
  if (error_.empty() && !seen_[static_cast<std::size_t>(Member::kStart)]) {
    error_ = "start: required member missing";
  }
  if (error_.empty() && !seen_[static_cast<std::size_t>(Member::kGoal)]) {
    error_ = "goal: required member missing";
  }
  if (error_.empty() && !out_.request.blocked.empty()) {
    try {
      validate_blocked(out_.request.blocked);
    } catch (const UsageError& e) {
      error_ = std::string("block: ") + e.what();
    }
  }
  return error_;
}

}  // namespace

std::string parse_request_line(const std::string& line, RequestLine& out) {
  out.id_json = "null";
  out.request = PlanRequest{};
  std::string error;
  try {
    if (line.size() > detail::kMaxRequestLineBytes) {
      error = detail::too_long_message(line.size());
    } else {
      RequestReader reader(out);
      PlainJson::sax_parse(line, &reader);
      error = reader.finish();
    }
  } catch (const std::exception& e) {
    error = std::string("internal error: ") + e.what();
  } catch (...) {
    error = "internal error: unknown exception";
  }
  if (!error.empty()) out.request = PlanRequest{};
  return error;
}

}  // namespace laneplan
