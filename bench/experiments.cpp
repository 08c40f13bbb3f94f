// experiments: the comparison of Sec. IV of the paper on the demo garage.
//
//   experiments [--map MAP.yaml] [--experiment1 CSV] [--experiment2 CSV] [--cycles N]
//               [--random N] [--seed S] [--out DIR] [--planners LIST] ...
//
// Four planners, in the paper's column order: hybrid_astar_ss, dijkstra, dijkstra_ss,
// ours. Experiment 1: start and goal in passages; Experiment 2: start and goal in two
// different intersections. For each, the fixed query of data/experiments/*.csv gives
// the paper's table (t = mean of --cycles consecutive plans, l, d_e, theta_e, and t as
// a multiple of ours), and --random N random queries of the same kind give medians.
// Every path is scored by laneplan::compute_metrics. With --out DIR the tables are
// written as CSV and Markdown and each fixed query is drawn as an SVG whose path points
// are coloured by their theta_e (the paper's Fig. 6 and 7).
//
// Exit codes: 0 done (failed queries are results, shown as their status), 2 bad
// arguments or a file that cannot be read or written.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "baselines/common.hpp"
#include "baselines/grid_dijkstra.hpp"
#include "baselines/hybrid_astar.hpp"
#include "baselines/lane_distance.hpp"
#include "baselines/ours.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/picture.hpp"

namespace {

namespace bl = laneplan::baselines;
using laneplan::Point2;
using laneplan::Pose2;
using Clock = std::chrono::steady_clock;

constexpr int kExitOk = 0;
constexpr int kExitBad = 2;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// A bad argument or an unusable file: exit 2 with the message.
class ArgError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Args {
  std::string map = LANEPLAN_SOURCE_DIR "/data/garage/garage.yaml";
  std::string experiment1 = LANEPLAN_SOURCE_DIR "/data/experiments/experiment1.csv";
  std::string experiment2 = LANEPLAN_SOURCE_DIR "/data/experiments/experiment2.csv";
  int cycles = 100;
  int random = 200;
  std::uint64_t seed = 20261212;
  std::string out;
  std::vector<std::string> planners = {"hybrid_astar_ss", "dijkstra", "dijkstra_ss", "ours"};
  /// A planner whose first cycle takes longer than 1 s is timed over as many cycles as
  /// fit this budget (at least 1, at most --cycles). Unit: seconds.
  double slow_budget = 30.0;
  bl::HybridAStarOptions hybrid;
  bl::DijkstraSsOptions ss;
};

// --- queries -----------------------------------------------------------------------------

struct Query {
  std::string name;
  Pose2 start;
  Pose2 goal;
};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, sep)) out.push_back(cell);
  return out;
}

/// name,start_x,start_y,start_theta,goal_x,goal_y,goal_theta (header line, '#' comments).
std::vector<Query> read_queries(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ArgError(path + ": cannot be read");
  std::vector<Query> out;
  std::string line;
  int number = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    const auto cells = split(line, ',');
    if (cells.size() != 7) {
      throw ArgError(path + ":" + std::to_string(number) + ": expected 7 columns, got " +
                     std::to_string(cells.size()));
    }
    Query q;
    q.name = cells[0];
    double v[6];
    for (int i = 0; i < 6; ++i) {
      try {
        std::size_t used = 0;
        v[i] = std::stod(cells[i + 1], &used);
        if (used != cells[i + 1].size() || !std::isfinite(v[i])) throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw ArgError(path + ":" + std::to_string(number) + ": \"" + cells[i + 1] +
                       "\" is not a number");
      }
    }
    q.start = Pose2{v[0], v[1], v[2]};
    q.goal = Pose2{v[3], v[4], v[5]};
    out.push_back(q);
  }
  if (out.empty()) throw ArgError(path + ": no query");
  return out;
}

/// Heading of the closest lane at p: the pose a robot standing there would have.
double lane_heading(const laneplan::Map& map, Point2 p) {
  const auto closest = map.closest_lanes(p);
  return closest.empty() ? 0.0 : map.lane(closest.front().lane).heading;
}

/// Kind and index of the area at p ("none" outside every area).
std::string where(const laneplan::Map& map, Point2 p) {
  const auto a = map.locate(p);
  if (!a) return "none";
  const auto& area = map.data().areas[a->index];
  return std::string(laneplan::to_string(a->kind)) + " " + area.id;
}

// --- running -----------------------------------------------------------------------------

struct Measured {
  bl::Status status = bl::Status::kNoPath;
  double t = 0.0;            ///< seconds per plan
  int cycles = 0;            ///< plans timed for t
  std::size_t expanded = 0;  ///< cells settled or states expanded (warm-up plan)
  laneplan::PathMetrics metrics;
  laneplan::Path path;
};

/// One warm-up plan (its path is the one scored), then `cycles` consecutive plans
/// timed together. Slow planners: see Args::slow_budget.
Measured measure(bl::BaselinePlanner& planner, const laneplan::Map& map, const Query& q, int cycles,
                 double slow_budget) {
  Measured m;
  const auto t0 = Clock::now();
  bl::PlanOutput first = planner.plan(q.start, q.goal);
  const double t_first = seconds_since(t0);
  m.status = first.status;
  m.expanded = first.expanded;
  if (first.ok()) m.metrics = laneplan::compute_metrics(map, first.path);
  m.path = std::move(first.path);
  int n = cycles;
  if (t_first > 1.0) {
    n = std::clamp(static_cast<int>(slow_budget / t_first), 1, cycles);
  }
  const auto t1 = Clock::now();
  for (int i = 0; i < n; ++i) {
    const bl::PlanOutput out = planner.plan(q.start, q.goal);
    if (out.status != m.status) m.status = out.status;  // (deterministic planners: never)
  }
  m.t = seconds_since(t1) / n;
  m.cycles = n;
  return m;
}

std::string number(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// Display names of the paper's columns.
std::string display_name(const std::string& planner) {
  if (planner == "hybrid_astar_ss") return "Hybrid-A*-in-SS";
  if (planner == "dijkstra") return "Dijkstra";
  if (planner == "dijkstra_ss") return "Dijkstra-in-SS";
  if (planner == "ours") return "Ours";
  return planner;
}

struct Row {
  std::string planner;
  bool ok = false;
  std::string failure;  ///< status text when not ok
  double t = 0.0, l = 0.0, d_e = 0.0, theta_e = 0.0;
  std::string note;  ///< e.g. cycles timed, ok counts
};

std::string table_markdown(const std::string& title, const std::vector<Row>& rows,
                           const std::string& t_label) {
  const Row* ours = nullptr;
  for (const Row& r : rows) {
    if (r.planner == "ours") ours = &r;
  }
  std::string md = "**" + title + "**\n\n|  |";
  for (const Row& r : rows) md += " " + display_name(r.planner) + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < rows.size(); ++i) md += "---|";
  md += "\n";
  auto line = [&](const std::string& label, auto value) {
    md += "| " + label + " |";
    for (const Row& r : rows) md += " " + (r.ok ? value(r) : r.failure) + " |";
    md += "\n";
  };
  line(t_label, [](const Row& r) { return number(r.t, 6); });
  line("l (m)", [](const Row& r) { return number(r.l, 3); });
  line("d_e (m)", [](const Row& r) { return number(r.d_e, 3); });
  line("θ_e (rad)", [](const Row& r) { return number(r.theta_e, 3); });
  if (ours != nullptr) {
    md += "| t / t_ours |";
    for (const Row& r : rows) {
      if (r.t > 0.0 && ours->t > 0.0) {
        md += " " + number(r.t / ours->t, r.t / ours->t >= 100 ? 0 : 1) + "× |";
      } else {
        md += " – |";
      }
    }
    md += "\n";
  }
  std::string notes;
  for (const Row& r : rows) {
    if (!r.note.empty()) notes += "- " + display_name(r.planner) + ": " + r.note + "\n";
  }
  if (!notes.empty()) md += "\n" + notes;
  return md;
}

std::string table_csv(const std::vector<Row>& rows, bool with_counts) {
  std::string csv = "planner,t_s,l_m,d_e_m,theta_e_rad";
  if (with_counts) csv += ",note";
  csv += "\n";
  for (const Row& r : rows) {
    // A failure keeps its status in every column: a number there would be invented.
    auto cell = [&](double v, int digits) { return r.ok ? number(v, digits) : r.failure; };
    csv += r.planner + "," + cell(r.t, 9) + "," + cell(r.l, 4) + "," + cell(r.d_e, 4) + "," +
           cell(r.theta_e, 4);
    if (with_counts) csv += ",\"" + r.note + "\"";
    csv += "\n";
  }
  return csv;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw ArgError(path + ": cannot be written");
}

// --- the SVG of one experiment (Fig. 6, 7) ------------------------------------------------

/// Colour of an angle error in [0, pi]: blue (on the lane's heading) through yellow
/// (across it) to red (against it).
std::string error_colour(double e) {
  static const double stops[5][3] = {
      {0, 0, 204}, {0, 160, 255}, {255, 208, 0}, {255, 96, 0}, {176, 0, 0}};
  const double u = std::clamp(e / M_PI, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(u));
  const double f = u - i;
  char buf[16];
  int c[3];
  for (int k = 0; k < 3; ++k) {
    c[k] = static_cast<int>(std::lround(stops[i][k] + f * (stops[i + 1][k] - stops[i][k])));
  }
  std::snprintf(buf, sizeof buf, "#%02X%02X%02X", c[0], c[1], c[2]);
  return buf;
}

struct Panel {
  std::string planner;
  const Measured* result = nullptr;
};

/// laneplan's own SVG of the map, drawn once and used in every panel: its
/// content (what lies inside <svg>) and its viewBox size, metres.
struct MapPicture {
  std::string content;
  double vw = 0.0;
  double vh = 0.0;
};

MapPicture map_picture(const laneplan::Map& map, const laneplan::SvgOptions& options) {
  const std::string map_svg = laneplan::render_svg(map, nullptr, options);
  const std::size_t open = map_svg.find("<svg");
  const std::size_t open_end = map_svg.find('>', open);
  const std::size_t close = map_svg.rfind("</svg>");
  MapPicture pic;
  const std::size_t vb = map_svg.find("viewBox=\"", open);
  if (open == std::string::npos || close == std::string::npos || vb == std::string::npos ||
      std::sscanf(map_svg.c_str() + vb, "viewBox=\"0 0 %lf %lf\"", &pic.vw, &pic.vh) != 2) {
    throw std::runtime_error("unexpected output of laneplan::render_svg");
  }
  pic.content = map_svg.substr(open_end + 1, close - open_end - 1);
  return pic;
}

/// The colour bar of theta_e at the top right of a picture `width` pixels wide.
std::string theta_colour_bar(double width, double gap) {
  const double bw = 360.0, bx = width - 2.0 * gap - bw, by = 12.0, bh = 16.0;
  std::string s = "<text x=\"" + number(bx - 10, 0) + "\" y=\"" + number(by + 13, 0) +
                  "\" font-size=\"14\" text-anchor=\"end\">θ_e of each path point (rad)</text>\n";
  s += "<rect x=\"" + number(bx, 0) + "\" y=\"" + number(by, 0) + "\" width=\"" + number(bw, 0) +
       "\" height=\"" + number(bh, 0) + "\" fill=\"url(#theta-scale)\" stroke=\"#333\"/>\n";
  static const char* const ticks[5] = {"0", "π/4", "π/2", "3π/4", "π"};
  for (int i = 0; i <= 4; ++i) {
    const double x = bx + bw * i / 4.0;
    s += "<line x1=\"" + number(x, 1) + "\" y1=\"" + number(by + bh, 0) + "\" x2=\"" +
         number(x, 1) + "\" y2=\"" + number(by + bh + 5, 0) + "\" stroke=\"#333\"/>\n";
    s += "<text x=\"" + number(x, 1) + "\" y=\"" + number(by + bh + 19, 0) +
         "\" font-size=\"13\" text-anchor=\"middle\">" + ticks[i] + "</text>\n";
  }
  return s;
}

/// Map coordinates to the writer's frame (src/output/svg.cpp): x = mx - min_x +
/// margin, y = vh - margin - (my - min_y); the margin is 1 % of the larger side, >= 1 m.
struct SvgFrame {
  laneplan::Bounds2 b;
  double margin = 0.0;
  double vh = 0.0;
  std::string x(double mx) const { return number(mx - b.min_x + margin, 3); }
  std::string y(double my) const { return number(vh - margin - (my - b.min_y), 3); }
};

/// The path as polylines, its segments grouped by the colour of theta_e at their
/// first point.
std::string path_polylines(const laneplan::Map& map, const laneplan::Path& path,
                           const SvgFrame& f) {
  std::string s =
      "<g fill=\"none\" stroke-width=\"0.45\" stroke-linecap=\"round\" "
      "stroke-linejoin=\"round\">\n";
  std::string current;
  std::string points;
  auto flush = [&] {
    if (!points.empty()) s += "<polyline stroke=\"" + current + "\" points=\"" + points + "\"/>\n";
    points.clear();
  };
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const auto& p = path[i];
    const auto e =
        laneplan::compute_metrics(map, std::vector<Pose2>{Pose2{p.x, p.y, p.theta}}).theta_e;
    // 24 buckets: finer than the eye tells apart on a thin line.
    const double bucket = std::floor(std::clamp(e / M_PI, 0.0, 1.0) * 23.999) / 23.0;
    const std::string colour = error_colour(bucket * M_PI);
    if (colour != current) {
      flush();
      current = colour;
      points = f.x(p.x) + "," + f.y(p.y);
    }
    points += " " + f.x(path[i + 1].x) + "," + f.y(path[i + 1].y);
  }
  flush();
  return s + "</g>\n";
}

/// One panel: its label, the map and one planner's path, start and goal.
std::string panel_svg(const laneplan::Map& map, const Query& q, const Panel& panel,
                      const SvgFrame& f, double px, double band, double pw, double ph, double vw) {
  const Measured& m = *panel.result;
  std::string label = display_name(panel.planner);
  if (m.status == bl::Status::kOk) {
    label += ": l " + number(m.metrics.length, 1) + " m, d_e " + number(m.metrics.d_e, 3) +
             " m, θ_e " + number(m.metrics.theta_e, 3) + " rad";
  } else {
    label += ": " + std::string(bl::to_string(m.status));
  }
  std::string s = "<text x=\"" + number(px, 0) + "\" y=\"" + number(band - 12, 0) +
                  "\" font-size=\"18\" font-weight=\"bold\">" + label + "</text>\n";
  s += "<svg x=\"" + number(px, 0) + "\" y=\"" + number(band, 0) + "\" width=\"" + number(pw, 0) +
       "\" height=\"" + number(ph, 0) + "\" viewBox=\"0 0 " + number(vw, 3) + " " +
       number(f.vh, 3) + "\">\n";
  s += "<use href=\"#map\" xlink:href=\"#map\"/>\n";
  if (m.status == bl::Status::kOk && m.path.size() >= 2) s += path_polylines(map, m.path, f);
  s += "<circle cx=\"" + f.x(q.start.x) + "\" cy=\"" + f.y(q.start.y) +
       "\" r=\"0.9\" fill=\"#2E7D32\" stroke=\"white\" stroke-width=\"0.2\"/>\n";
  s += "<circle cx=\"" + f.x(q.goal.x) + "\" cy=\"" + f.y(q.goal.y) +
       "\" r=\"0.9\" fill=\"#C62828\" stroke=\"white\" stroke-width=\"0.2\"/>\n";
  return s + "</svg>\n";
}

std::string svg_experiment(const laneplan::Map& map, const std::string& title, const Query& q,
                           const std::vector<Panel>& panels) {
  laneplan::SvgOptions options;
  options.scale = 8.0;
  const MapPicture pic = map_picture(map, options);
  const laneplan::Bounds2 b = map.bounds();
  const SvgFrame f{b, std::max(1.0, 0.01 * std::max(b.max_x - b.min_x, b.max_y - b.min_y)), pic.vh};
  const double pw = pic.vw * options.scale;  // panel size, pixels
  const double ph = pic.vh * options.scale;
  const double band = 110.0;  // title, colour bar and panel labels
  const double gap = 20.0;
  const double width = panels.size() * pw + (panels.size() + 1) * gap;
  const double height = band + ph + gap;
  std::string s;
  s.reserve(pic.content.size() + (1 << 20));
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
       "version=\"1.1\" width=\"" +
       number(width, 0) + "\" height=\"" + number(height, 0) + "\" viewBox=\"0 0 " +
       number(width, 0) + " " + number(height, 0) + "\">\n";
  s += "<defs>\n<linearGradient id=\"theta-scale\" x1=\"0\" x2=\"1\" y1=\"0\" y2=\"0\">\n";
  for (int i = 0; i <= 8; ++i) {
    s += "<stop offset=\"" + number(i / 8.0, 3) + "\" stop-color=\"" +
         error_colour(M_PI * i / 8.0) + "\"/>\n";
  }
  s += "</linearGradient>\n<g id=\"map\">\n" + pic.content + "</g>\n</defs>\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<g font-family=\"sans-serif\" fill=\"#111\">\n";
  s += "<text x=\"" + number(gap, 0) + "\" y=\"28\" font-size=\"20\" font-weight=\"bold\">" +
       title + "</text>\n";
  s += theta_colour_bar(width, gap);
  char se[160];
  std::snprintf(se, sizeof se, "start (%.2f, %.2f) in %s, goal (%.2f, %.2f) in %s", q.start.x,
                q.start.y, where(map, {q.start.x, q.start.y}).c_str(), q.goal.x, q.goal.y,
                where(map, {q.goal.x, q.goal.y}).c_str());
  s += "<text x=\"" + number(gap, 0) + "\" y=\"52\" font-size=\"14\">" + se + "</text>\n";
  for (std::size_t k = 0; k < panels.size(); ++k) {
    s += panel_svg(map, q, panels[k], f, gap + k * (pw + gap), band, pw, ph, pic.vw);
  }
  s += "</g>\n</svg>\n";
  return s;
}

// --- the experiments ---------------------------------------------------------------------

struct Planners {
  std::vector<std::unique_ptr<bl::BaselinePlanner>> list;
};

Planners make_planners(const std::shared_ptr<const laneplan::Map>& map, const Args& args) {
  Planners p;
  const auto t0 = Clock::now();
  const double band = std::max(args.hybrid.deviation_band, args.ss.d_max);
  auto field = std::make_shared<const bl::LaneDistanceField>(*map, band);
  std::printf("lane distance field (band %.1f m): %.0f ms\n", band, 1e3 * seconds_since(t0));
  for (const std::string& name : args.planners) {
    const auto t1 = Clock::now();
    if (name == "hybrid_astar_ss") {
      p.list.push_back(std::make_unique<bl::HybridAStarPlanner>(map, args.hybrid, field));
    } else if (name == "dijkstra") {
      p.list.push_back(std::make_unique<bl::DijkstraPlanner>(map));
    } else if (name == "dijkstra_ss") {
      p.list.push_back(std::make_unique<bl::DijkstraSsPlanner>(map, args.ss, field));
    } else if (name == "ours") {
      p.list.push_back(std::make_unique<bl::OursPlanner>(map));
    } else {
      throw ArgError("--planners: unknown planner \"" + name +
                     "\" (hybrid_astar_ss, dijkstra, dijkstra_ss, ours)");
    }
    std::printf("construct %-16s %.0f ms\n", name.c_str(), 1e3 * seconds_since(t1));
  }
  return p;
}

void check_kind(const laneplan::Map& map, const Query& q, laneplan::AreaKind kind,
                const std::string& experiment) {
  for (const Pose2& p : {q.start, q.goal}) {
    const auto a = map.locate(Point2{p.x, p.y});
    if (!a || a->kind != kind) {
      std::printf("warning: %s query %s: (%.3f, %.3f) is in %s, not a %s\n", experiment.c_str(),
                  q.name.c_str(), p.x, p.y, where(map, {p.x, p.y}).c_str(),
                  laneplan::to_string(kind));
    }
  }
}

void fixed_experiment(int number_, const laneplan::Map& map, Planners& planners, const Query& q,
                      const Args& args, const std::string& label) {
  std::printf("\n== Experiment %d (%s): %s ==\n", number_, label.c_str(), q.name.c_str());
  std::printf("start (%.3f, %.3f, %.3f) in %s; goal (%.3f, %.3f, %.3f) in %s\n", q.start.x,
              q.start.y, q.start.theta, where(map, {q.start.x, q.start.y}).c_str(), q.goal.x,
              q.goal.y, q.goal.theta, where(map, {q.goal.x, q.goal.y}).c_str());
  std::vector<Measured> results;
  std::vector<Row> rows;
  for (auto& planner : planners.list) {
    const auto t0 = Clock::now();
    Measured m = measure(*planner, map, q, args.cycles, args.slow_budget);
    Row r;
    r.planner = planner->name();
    r.ok = m.status == bl::Status::kOk;
    r.failure = bl::to_string(m.status);
    r.t = m.t;
    r.l = m.metrics.length;
    r.d_e = m.metrics.d_e;
    r.theta_e = m.metrics.theta_e;
    if (m.cycles < args.cycles) {
      r.note = "t over " + std::to_string(m.cycles) + " of " + std::to_string(args.cycles) +
               " cycles (one cycle > 1 s)";
    }
    if (!r.ok) {
      r.note += std::string(r.note.empty() ? "" : "; ") + "status " + r.failure + " after " +
                number(m.t, 3) + " s a cycle";
    }
    std::printf(
        "  %-16s %-8s t %.6f s (%d cycles, %.1f s)  l %.3f  d_e %.3f  theta_e %.3f  expanded "
        "%zu\n",
        r.planner.c_str(), r.failure.c_str(), m.t, m.cycles, seconds_since(t0), r.l, r.d_e,
        r.theta_e, m.expanded);
    std::fflush(stdout);
    if (const auto* ours = dynamic_cast<const bl::OursPlanner*>(planner.get())) {
      // Which of the library's cases planned it: Case 2 only once the library has it.
      std::printf("  %-16s case %s\n", "", laneplan::to_string(ours->last().plan_case));
      r.note = std::string("planned as ") + laneplan::to_string(ours->last().plan_case);
    }
    rows.push_back(r);
    results.push_back(std::move(m));
  }
  const std::string title = number_ == 1 ? "Table I. Experiment 1 (start and goal in passages)"
                                         : "Table II. Experiment 2 (start and goal in "
                                           "different intersections)";
  const std::string md =
      table_markdown(title, rows, "t (s), mean of " + std::to_string(args.cycles) + " cycles");
  std::printf("\n%s\n", md.c_str());
  if (!args.out.empty()) {
    const std::string stem = args.out + "/table" + std::to_string(number_);
    write_file(stem + ".csv", table_csv(rows, false));
    write_file(stem + ".md", md);
    std::vector<Panel> panels;
    for (std::size_t i = 0; i < rows.size(); ++i)
      panels.push_back(Panel{rows[i].planner, &results[i]});
    const std::string svg_title = number_ == 1 ? "Experiment 1: start and goal in passages"
                                               : "Experiment 2: start and goal in different "
                                                 "intersections";
    write_file(args.out + "/experiment" + std::to_string(number_) + ".svg",
               svg_experiment(map, svg_title, q, panels));
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// n random queries of one experiment's kind: passages (1) or two different
/// intersections (2). Headings: the closest lane's, as for the fixed queries.
std::vector<Query> random_queries(const laneplan::Map& map, int experiment, int n,
                                  std::uint64_t seed) {
  laneplan::SampleOptions o;
  o.passages = experiment == 1;
  o.parkings = false;
  o.intersections = experiment == 2;
  std::vector<Query> out;
  const auto starts = laneplan::sample_free_points(map, 4 * n, seed, o);
  const auto goals = laneplan::sample_free_points(map, 4 * n, seed + 1, o);
  for (std::size_t i = 0; i < starts.size() && i < goals.size() && static_cast<int>(out.size()) < n;
       ++i) {
    if (experiment == 2) {
      const auto a = map.locate(starts[i]);
      const auto b = map.locate(goals[i]);
      if (!a || !b || a->index == b->index) continue;  // the same intersection: not Case 2
    }
    Query q;
    q.name = "random" + std::to_string(out.size());
    q.start = Pose2{starts[i].x, starts[i].y, lane_heading(map, starts[i])};
    q.goal = Pose2{goals[i].x, goals[i].y, lane_heading(map, goals[i])};
    out.push_back(q);
  }
  return out;
}

void random_experiment(int number_, const laneplan::Map& map, Planners& planners,
                       const Args& args) {
  const auto queries = random_queries(map, number_, args.random, args.seed + 10 * number_);
  std::printf("\n== Random queries of Experiment %d: %zu ==\n", number_, queries.size());
  const std::size_t np = planners.list.size();
  // values[p][q]; a query counts for the medians only when every planner solved it,
  // so that all columns are medians over the same queries.
  std::vector<std::vector<Measured>> values(np);
  std::vector<double> planner_seconds(np, 0.0);
  const auto t_all = Clock::now();
  for (std::size_t qi = 0; qi < queries.size(); ++qi) {
    const Query& q = queries[qi];
    for (std::size_t p = 0; p < np; ++p) {
      const auto t0 = Clock::now();
      bl::PlanOutput out = planners.list[p]->plan(q.start, q.goal);
      Measured m;
      m.t = seconds_since(t0);
      planner_seconds[p] += m.t;
      m.status = out.status;
      if (out.ok()) m.metrics = laneplan::compute_metrics(map, out.path);
      values[p].push_back(std::move(m));
    }
    if ((qi + 1) % 25 == 0) {
      std::printf("  %zu queries, %.0f s\n", qi + 1, seconds_since(t_all));
      std::fflush(stdout);
    }
  }
  std::vector<std::size_t> common;
  for (std::size_t qi = 0; qi < queries.size(); ++qi) {
    bool all = true;
    for (std::size_t p = 0; p < np; ++p) all = all && values[p][qi].status == bl::Status::kOk;
    if (all) common.push_back(qi);
  }
  std::vector<Row> rows;
  for (std::size_t p = 0; p < np; ++p) {
    Row r;
    r.planner = planners.list[p]->name();
    std::vector<double> t, l, d, th;
    for (std::size_t qi : common) {
      const Measured& m = values[p][qi];
      t.push_back(m.t);
      l.push_back(m.metrics.length);
      d.push_back(m.metrics.d_e);
      th.push_back(m.metrics.theta_e);
    }
    r.ok = !common.empty();
    r.failure = "no common query";
    r.t = median(t);
    r.l = median(l);
    r.d_e = median(d);
    r.theta_e = median(th);
    std::vector<int> counts(5, 0);
    for (const Measured& m : values[p]) ++counts[static_cast<int>(m.status)];
    r.note = std::to_string(counts[0]) + "/" + std::to_string(queries.size()) + " ok";
    for (int s = 1; s < 5; ++s) {
      if (counts[s] > 0) {
        r.note +=
            ", " + std::to_string(counts[s]) + " " + bl::to_string(static_cast<bl::Status>(s));
      }
    }
    r.note += "; " + number(planner_seconds[p], 1) + " s in all";
    rows.push_back(r);
  }
  const std::string title = "Experiment " + std::to_string(number_) + ", " +
                            std::to_string(queries.size()) + " random queries (seed " +
                            std::to_string(args.seed + 10 * number_) + "): medians over the " +
                            std::to_string(common.size()) + " queries every planner solved";
  const std::string md = table_markdown(title, rows, "t (s), one plan each");
  std::printf("\n%s\n", md.c_str());
  if (!args.out.empty()) {
    const std::string stem = args.out + "/random" + std::to_string(number_);
    write_file(stem + ".csv", table_csv(rows, true));
    write_file(stem + ".md", md);
  }
}

/// The command line's options, read into args and plain_heuristic.
void add_options(CLI::App& app, Args& args, bool& plain_heuristic) {
  app.add_option("--map", args.map, "Map manifest (YAML); default: the demo garage");
  app.add_option("--experiment1", args.experiment1, "Queries of Experiment 1 (CSV)");
  app.add_option("--experiment2", args.experiment2, "Queries of Experiment 2 (CSV)");
  app.add_option("--cycles", args.cycles, "Consecutive plans timed for t (default 100)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--random", args.random,
                 "Random queries per experiment, reported as medians; 0: none (default 200)")
      ->check(CLI::Range(0, 100000));
  app.add_option("--seed", args.seed, "Seed of the random queries (default 20261212)");
  app.add_option("--out", args.out,
                 "Write table{1,2}.{csv,md}, random{1,2}.{csv,md}, experiment{1,2}.svg to DIR");
  app.add_option("--planners", args.planners,
                 "Planners to run, in this order (default: hybrid_astar_ss dijkstra "
                 "dijkstra_ss ours)")
      ->delimiter(',');
  app.add_option("--slow-budget", args.slow_budget,
                 "Seconds of timing for a planner whose cycle is > 1 s (default 30)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--ha-time-limit", args.hybrid.time_limit,
                 "Hybrid A* time limit per plan, seconds (default 10)")
      ->check(CLI::Range(1e-3, 1e6));
  app.add_option("--ha-iterations", args.hybrid.max_iterations,
                 "Hybrid A* expansion limit per plan (default 2000000)")
      ->check(CLI::Range(static_cast<std::int64_t>(1), static_cast<std::int64_t>(1) << 40));
  app.add_option("--ha-radius", args.hybrid.turning_radius,
                 "Hybrid A* minimum turning radius, metres (default 0.5)")
      ->check(CLI::Range(1e-3, 100.0));
  app.add_option("--ha-cell", args.hybrid.cell_size,
                 "Hybrid A* state cell, metres (default 0.1); --ha-step is its primitive length")
      ->check(CLI::Range(1e-3, 10.0));
  app.add_option("--ha-step", args.hybrid.step,
                 "Hybrid A* primitive arc length, metres (default 0.15)")
      ->check(CLI::Range(1e-3, 10.0));
  app.add_option("--ha-heuristic-cell", args.hybrid.heuristic_cell,
                 "Hybrid A* heuristic grid cell, metres (default 0.1)")
      ->check(CLI::Range(1e-3, 10.0));
  app.add_flag("--ha-plain-heuristic", plain_heuristic,
               "Hybrid A* grid heuristic without the deviation term (plain grid distance)");
  app.add_option("--ss-weight", args.ss.weight, "Dijkstra-in-SS weight w_ss (default 1)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--ss-dmax", args.ss.d_max, "Dijkstra-in-SS saturation d_max, metres (default 2)")
      ->check(CLI::Range(1e-3, 1e3));
}

int run(int argc, char** argv) {
  Args args;
  CLI::App app{"experiments: the comparison of Sec. IV (Tables I and II) on a garage map.",
               "experiments"};
  bool plain_heuristic = false;
  add_options(app, args, plain_heuristic);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "experiments: " << e.what() << "\nRun with --help for more information.\n";
    return kExitBad;
  }
  args.hybrid.heuristic_deviation = !plain_heuristic;

  const auto t_all = Clock::now();
  if (!args.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.out, ec);
    if (ec) throw ArgError(args.out + ": cannot be created (" + ec.message() + ")");
  }
  const auto q1 = read_queries(args.experiment1);
  const auto q2 = read_queries(args.experiment2);
  auto t0 = Clock::now();
  auto map = laneplan::Map::build(laneplan::io::load_map(args.map));
  std::printf("map %s: %zu lanes, grid %d x %d at %g m, loaded and built in %.0f ms\n",
              args.map.c_str(), map->lane_count(), map->stats().grid_width,
              map->stats().grid_height, map->stats().grid_resolution, 1e3 * seconds_since(t0));
  Planners planners = make_planners(map, args);
  check_kind(*map, q1.front(), laneplan::AreaKind::kPassage, "experiment 1");
  check_kind(*map, q2.front(), laneplan::AreaKind::kIntersection, "experiment 2");
  {
    const auto a = map->locate({q2.front().start.x, q2.front().start.y});
    const auto b = map->locate({q2.front().goal.x, q2.front().goal.y});
    if (a && b && a->index == b->index) {
      std::printf("warning: experiment 2: start and goal are in the same area\n");
    }
  }

  fixed_experiment(1, *map, planners, q1.front(), args, "start and goal in passages");
  fixed_experiment(2, *map, planners, q2.front(), args,
                   "start and goal in different intersections");
  if (args.random > 0) {
    random_experiment(1, *map, planners, args);
    random_experiment(2, *map, planners, args);
  }
  std::printf("\ntotal wall time: %.1f s\n", seconds_since(t_all));
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const ArgError& e) {
    std::cerr << "experiments: " << e.what() << "\n";
    return kExitBad;
  } catch (const std::exception& e) {
    std::cerr << "experiments: " << e.what() << "\n";
    return kExitBad;
  }
}
