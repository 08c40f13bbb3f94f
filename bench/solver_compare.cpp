// The curvature-bounded reference line as a continuous problem, solved by three
// general solvers, against the drivable line's construction (docs/design.md
// §3.11, "Why no continuous solver"). Built only where NLopt and Ipopt are
// installed (libnlopt-dev, coinor-libipopt-dev); not part of ci/.
//
//   build/release/bench/solver_compare [--queries N] [--radius R] [--seed S] [--budget SECONDS]
//
// For N random demo-garage plans (no headings), the raw points r_0 .. r_{n-1},
// h apart (spacing 0.1 m), each solver is given
//
//   min  sum ||x_{i-1} - 2 x_i + x_{i+1}||^2 + w sum ||x_i - r_i||^2
//   s.t. ||x_{i-1} - 2 x_i + x_{i+1}||^2 <= (h^2 / R)^2,   ||x_i - r_i||^2 <= (3 R)^2
//
// with both ends fixed, w = 0.001 (smooth_pull). Obstacles are left out: each
// solver gets an easier problem than the construction, which also checks every
// chord. A plan counts as solved when the solver stops within its budget and the
// discrete curvature of its points (as PlanResult::curvature) is within
// 1/R + 1 %. Prints, per method, the share solved and the median time.
#include <nlopt.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "laneplan/demo/sampling.hpp"
#include "laneplan/io.hpp"
#include "laneplan/planner.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Args {
  std::size_t queries = 20;
  double radius = 0.5;
  std::uint64_t seed = 20261221;
  double budget = 2.0;  ///< seconds a solver may take on one plan
};

/// One plan's problem: the raw points and the bounds.
struct Problem {
  std::vector<double> r;  ///< x0 y0 x1 y1 ... of every point
  double b2 = 0;          ///< (h^2 / R)^2
  double d2 = 0;          ///< (3 R)^2
  double w = 0.001;
  std::size_t n() const { return r.size() / 2; }
};

/// Second difference at interior point i of the full point vector z.
void second(const std::vector<double>& z, std::size_t i, double& ax, double& ay) {
  ax = z[2 * i - 2] - 2 * z[2 * i] + z[2 * i + 2];
  ay = z[2 * i - 1] - 2 * z[2 * i + 1] + z[2 * i + 3];
}

double objective(const Problem& p, const std::vector<double>& z) {
  double f = 0;
  for (std::size_t i = 1; i + 1 < p.n(); ++i) {
    double ax, ay;
    second(z, i, ax, ay);
    f += ax * ax + ay * ay;
  }
  for (std::size_t k = 0; k < z.size(); ++k) f += p.w * (z[k] - p.r[k]) * (z[k] - p.r[k]);
  return f;
}

/// Max discrete curvature: turning angle over the mean of the two segments.
double max_curvature(const std::vector<double>& z) {
  double best = 0;
  for (std::size_t i = 1; i + 1 < z.size() / 2; ++i) {
    const double ux = z[2 * i] - z[2 * i - 2], uy = z[2 * i + 1] - z[2 * i - 1];
    const double vx = z[2 * i + 2] - z[2 * i], vy = z[2 * i + 3] - z[2 * i + 1];
    const double lu = std::hypot(ux, uy), lv = std::hypot(vx, vy);
    if (lu <= 1e-9 || lv <= 1e-9) continue;
    best = std::max(best,
                    std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) / (0.5 * (lu + lv)));
  }
  return best;
}

// --- Eigen: penalty Gauss-Newton on the banded system -------------------------------

/// Residuals' normal equations J^T J and J^T r for the points (x, y interleaved:
/// a second difference couples 6 unknowns, so the matrix stays banded).
void normal_equations(const Problem& p, const std::vector<double>& z, double mu,
                      Eigen::SparseMatrix<double>& a, Eigen::VectorXd& g) {
  const std::size_t m = z.size();
  std::vector<Eigen::Triplet<double>> t;
  g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m));
  const auto add = [&](std::size_t i, std::size_t j, double v) {
    t.emplace_back(static_cast<int>(i), static_cast<int>(j), v);
  };
  for (std::size_t k = 0; k < m; ++k) {
    add(k, k, p.w);
    g[static_cast<Eigen::Index>(k)] += p.w * (z[k] - p.r[k]);
    const double e2 = [&] {
      const std::size_t q = k & ~std::size_t{1};
      return (z[q] - p.r[q]) * (z[q] - p.r[q]) + (z[q + 1] - p.r[q + 1]) * (z[q + 1] - p.r[q + 1]);
    }();
    if (e2 > p.d2) {  // penalty mu (e2 - d2)^2, linearised
      const double v = z[k] - p.r[k];
      add(k, k, mu * 4 * v * v);
      g[static_cast<Eigen::Index>(k)] += mu * 2 * (e2 - p.d2) * 2 * v;
    }
  }
  const double c[3] = {1, -2, 1};
  for (std::size_t i = 1; i + 1 < p.n(); ++i) {
    double ax, ay;
    second(z, i, ax, ay);
    const double s2 = ax * ax + ay * ay, over = s2 - p.b2;
    for (int dim = 0; dim < 2; ++dim) {
      const double a_d = dim == 0 ? ax : ay;
      for (int u = 0; u < 3; ++u) {
        const std::size_t ku = 2 * (i - 1 + u) + dim;
        g[static_cast<Eigen::Index>(ku)] += c[u] * a_d;
        for (int v = 0; v < 3; ++v) add(ku, 2 * (i - 1 + v) + dim, c[u] * c[v]);
      }
    }
    if (over <= 0) continue;  // penalty mu over^2: gradient 2 mu over * 2 a c
    for (int du = 0; du < 2; ++du)
      for (int u = 0; u < 3; ++u) {
        const std::size_t ku = 2 * (i - 1 + u) + du;
        const double ju = 2 * (du == 0 ? ax : ay) * c[u];
        g[static_cast<Eigen::Index>(ku)] += mu * over * ju;
        for (int dv = 0; dv < 2; ++dv)
          for (int v = 0; v < 3; ++v)
            add(ku, 2 * (i - 1 + v) + dv, mu * ju * 2 * (dv == 0 ? ax : ay) * c[v]);
      }
  }
  for (const std::size_t k : {std::size_t{0}, std::size_t{1}, m - 2, m - 1}) {  // ends fixed
    add(k, k, 1e12);
  }
  a.resize(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  a.setFromTriplets(t.begin(), t.end());
}

bool solve_eigen(const Problem& p, std::vector<double>& z, double budget) {
  const auto t0 = Clock::now();
  z = p.r;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>
      ldlt;
  for (double mu = 1e2; mu <= 1e10; mu *= 10) {
    for (int it = 0; it < 30; ++it) {
      if (std::chrono::duration<double>(Clock::now() - t0).count() > budget) return false;
      Eigen::SparseMatrix<double> a;
      Eigen::VectorXd g;
      normal_equations(p, z, mu, a, g);
      ldlt.compute(a);
      if (ldlt.info() != Eigen::Success) return false;
      const Eigen::VectorXd step = ldlt.solve(-g);
      for (std::size_t k = 0; k < z.size(); ++k) z[k] += step[static_cast<Eigen::Index>(k)];
      if (step.norm() < 1e-9) break;
    }
  }
  return true;
}

// --- Ipopt: interior point, sparse (MUMPS), limited-memory Hessian --------------------

class LineNlp : public Ipopt::TNLP {
 public:
  LineNlp(const Problem& p, std::vector<double>& out) : p_(p), out_(out) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(p_.r.size());
    m = static_cast<Ipopt::Index>(2 * (p_.n() - 2));
    nnz_jac = static_cast<Ipopt::Index>((p_.n() - 2) * (6 + 2));
    nnz_h = 3 * n;  // (k, k), (k, k - 2), (k, k - 4): x with x, y with y
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m,
                       Ipopt::Number* gl, Ipopt::Number* gu) override {
    for (Ipopt::Index k = 0; k < n; ++k) {
      const bool end = k < 2 || k >= n - 2;
      xl[k] = end ? p_.r[static_cast<std::size_t>(k)] : -1e19;
      xu[k] = end ? p_.r[static_cast<std::size_t>(k)] : 1e19;
    }
    for (Ipopt::Index c = 0; c < m; ++c) {
      gl[c] = -1e19;
      gu[c] = c % 2 == 0 ? p_.b2 : p_.d2;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    std::copy(p_.r.begin(), p_.r.begin() + n, x);
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = objective(p_, std::vector<double>(x, x + n));
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    const std::vector<double> z(x, x + n);
    std::fill(g, g + n, 0.0);
    for (std::size_t k = 0; k < z.size(); ++k) g[k] += 2 * p_.w * (z[k] - p_.r[k]);
    const double c[3] = {1, -2, 1};
    for (std::size_t i = 1; i + 1 < p_.n(); ++i) {
      double ax, ay;
      second(z, i, ax, ay);
      for (int u = 0; u < 3; ++u) {
        g[2 * (i - 1 + u)] += 2 * ax * c[u];
        g[2 * (i - 1 + u) + 1] += 2 * ay * c[u];
      }
    }
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index,
              Ipopt::Number* g) override {
    const std::vector<double> z(x, x + n);
    for (std::size_t i = 1; i + 1 < p_.n(); ++i) {
      double ax, ay;
      second(z, i, ax, ay);
      const double ex = z[2 * i] - p_.r[2 * i], ey = z[2 * i + 1] - p_.r[2 * i + 1];
      g[2 * (i - 1)] = ax * ax + ay * ay;
      g[2 * (i - 1) + 1] = ex * ex + ey * ey;
    }
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* v) override {
    const double c[3] = {1, -2, 1};
    std::size_t e = 0;
    const std::vector<double> z = x != nullptr ? std::vector<double>(x, x + n) : p_.r;
    for (std::size_t i = 1; i + 1 < p_.n(); ++i) {
      double ax, ay;
      second(z, i, ax, ay);
      const auto row = static_cast<Ipopt::Index>(2 * (i - 1));
      for (int u = 0; u < 3; ++u)
        for (int d = 0; d < 2; ++d, ++e) {
          if (v == nullptr) {
            rows[e] = row;
            cols[e] = static_cast<Ipopt::Index>(2 * (i - 1 + u) + d);
          } else {
            v[e] = 2 * (d == 0 ? ax : ay) * c[u];
          }
        }
      for (int d = 0; d < 2; ++d, ++e) {
        if (v == nullptr) {
          rows[e] = row + 1;
          cols[e] = static_cast<Ipopt::Index>(2 * i + d);
        } else {
          v[e] = 2 * (z[2 * i + d] - p_.r[2 * i + d]);
        }
      }
    }
    return true;
  }
  /// The exact Hessian: every term is quadratic, so it is constant but for the
  /// multipliers. Entry 3k + j is (k, k - 2j), present when k - 2j >= 0.
  bool eval_h(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number sigma, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* rows,
              Ipopt::Index* cols, Ipopt::Number* v) override {
    if (v == nullptr) {
      for (Ipopt::Index k = 0; k < n; ++k)
        for (Ipopt::Index j = 0; j < 3; ++j) {
          rows[3 * k + j] = k;
          cols[3 * k + j] = std::max<Ipopt::Index>(0, k - 2 * j);
        }
      return true;
    }
    std::fill(v, v + 3 * n, 0.0);
    const double c[3] = {1, -2, 1};
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) v[3 * k] += sigma * 2 * p_.w;
    for (std::size_t i = 1; i + 1 < p_.n(); ++i) {
      const double weight = 2 * sigma + 2 * lambda[2 * (i - 1)];
      for (int d = 0; d < 2; ++d)
        for (int u = 0; u < 3; ++u)
          for (int t = 0; t <= u; ++t) {  // row point i-1+u, column point i-1+t
            const std::size_t row = 2 * (i - 1 + u) + d;
            v[3 * row + (u - t)] += weight * c[u] * c[t];
          }
      for (int d = 0; d < 2; ++d) v[3 * (2 * i + d)] += 2 * lambda[2 * (i - 1) + 1];
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    ok = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    out_.assign(x, x + n);
  }
  bool ok = false;

 private:
  const Problem& p_;
  std::vector<double>& out_;
};

bool solve_ipopt(const Problem& p, std::vector<double>& z, double budget) {
  Ipopt::SmartPtr<LineNlp> nlp = new LineNlp(p, z);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("max_cpu_time", budget);
  app->Options()->SetNumericValue("tol", 1e-8);
  if (app->Initialize() != Ipopt::Solve_Succeeded) return false;
  app->OptimizeTNLP(nlp);
  return nlp->ok;
}

// --- NLopt: SLSQP and MMA, dense ---------------------------------------------------

struct NloptData {
  const Problem* p;
};

double nlopt_f(unsigned n, const double* x, double* grad, void* data) {
  const Problem& p = *static_cast<NloptData*>(data)->p;
  const std::vector<double> z(x, x + n);
  if (grad != nullptr) {
    std::fill(grad, grad + n, 0.0);
    for (std::size_t k = 0; k < n; ++k) grad[k] = 2 * p.w * (z[k] - p.r[k]);
    const double c[3] = {1, -2, 1};
    for (std::size_t i = 1; i + 1 < p.n(); ++i) {
      double ax, ay;
      second(z, i, ax, ay);
      for (int u = 0; u < 3; ++u) {
        grad[2 * (i - 1 + u)] += 2 * ax * c[u];
        grad[2 * (i - 1 + u) + 1] += 2 * ay * c[u];
      }
    }
  }
  return objective(p, z);
}

void nlopt_g(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const Problem& p = *static_cast<NloptData*>(data)->p;
  const std::vector<double> z(x, x + n);
  if (grad != nullptr) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  const double c[3] = {1, -2, 1};
  for (std::size_t i = 1; i + 1 < p.n(); ++i) {
    double ax, ay;
    second(z, i, ax, ay);
    const std::size_t row = 2 * (i - 1);
    const double ex = z[2 * i] - p.r[2 * i], ey = z[2 * i + 1] - p.r[2 * i + 1];
    result[row] = ax * ax + ay * ay - p.b2;
    result[row + 1] = ex * ex + ey * ey - p.d2;
    if (grad == nullptr) continue;
    for (int u = 0; u < 3; ++u) {
      grad[row * n + 2 * (i - 1 + u)] = 2 * ax * c[u];
      grad[row * n + 2 * (i - 1 + u) + 1] = 2 * ay * c[u];
    }
    grad[(row + 1) * n + 2 * i] = 2 * ex;
    grad[(row + 1) * n + 2 * i + 1] = 2 * ey;
  }
}

bool solve_nlopt(const Problem& p, std::vector<double>& z, double budget, nlopt_algorithm alg) {
  const unsigned n = static_cast<unsigned>(p.r.size());
  nlopt_opt opt = nlopt_create(alg, n);
  NloptData data{&p};
  std::vector<double> lo(n, -HUGE_VAL), hi(n, HUGE_VAL);
  for (const unsigned k : {0u, 1u, n - 2, n - 1}) lo[k] = hi[k] = p.r[k];
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, nlopt_f, &data);
  const std::vector<double> tol(2 * (p.n() - 2), 1e-10);
  nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(tol.size()), nlopt_g, &data,
                                   tol.data());
  nlopt_set_maxtime(opt, budget);
  nlopt_set_ftol_rel(opt, 1e-10);
  z = p.r;
  double f = 0;
  const nlopt_result res = nlopt_optimize(opt, z.data(), &f);
  nlopt_destroy(opt);
  return res > 0 && res != NLOPT_MAXTIME_REACHED;
}

// --- the comparison --------------------------------------------------------------------

struct Tally {
  const char* name;
  std::vector<double> ms;
  std::size_t solved = 0;
  bool overran = false;
};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--queries")
      a.queries = std::strtoull(argv[i + 1], nullptr, 10);
    else if (k == "--radius")
      a.radius = std::strtod(argv[i + 1], nullptr);
    else if (k == "--seed")
      a.seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (k == "--budget")
      a.budget = std::strtod(argv[i + 1], nullptr);
    else
      return std::fprintf(
                 stderr,
                 "usage: solver_compare [--queries N] [--radius R] [--seed S] [--budget S]\n"),
             2;
  }
  const auto map = laneplan::Map::build(
      laneplan::io::load_map(std::string(LANEPLAN_SOURCE_DIR) + "/data/garage/garage.yaml"));
  const laneplan::Planner raw(map);
  laneplan::PlannerOptions o;
  o.min_turn_radius = a.radius;
  const laneplan::Planner drive(map, o);
  const auto pts = laneplan::sample_free_points(*map, 2 * a.queries, a.seed);
  Tally tallies[] = {{"construction (drivable line)", {}, 0, false},
                     {"Eigen penalty Gauss-Newton", {}, 0, false},
                     {"Ipopt (MUMPS, exact Hessian)", {}, 0, false},
                     {"NLopt SLSQP", {}, 0, false},
                     {"NLopt MMA", {}, 0, false}};
  std::size_t planned = 0, points = 0;
  for (std::size_t q = 0; q + 1 < pts.size(); q += 2) {
    const laneplan::Pose2 s{pts[q].x, pts[q].y, 0}, g{pts[q + 1].x, pts[q + 1].y, 0};
    const laneplan::PlanResult r = raw.plan(s, g);
    if (!r.ok() || r.path.size() < 3) continue;
    ++planned;
    points += r.path.size();
    Problem p;
    for (const laneplan::PathPoint& pp : r.path) p.r.insert(p.r.end(), {pp.x, pp.y});
    const double h = o.spacing;
    p.b2 = std::pow(h * h / a.radius, 2);
    p.d2 = std::pow(3 * a.radius, 2);
    for (std::size_t m = 0; m < std::size(tallies); ++m) {
      // A method that overran its budget fivefold (a dense step does not stop
      // at the time limit) is not run again; the rest count as unsolved.
      if (tallies[m].overran) continue;
      std::vector<double> z;
      const auto t0 = Clock::now();
      bool stopped = true;
      if (m == 0) {
        const laneplan::PlanResult d = drive.plan(s, g);
        for (const laneplan::PathPoint& pp : d.path) z.insert(z.end(), {pp.x, pp.y});
        stopped = d.warnings.empty();
      } else if (m == 1) {
        stopped = solve_eigen(p, z, a.budget);
      } else if (m == 2) {
        stopped = solve_ipopt(p, z, a.budget);
      } else {
        stopped = solve_nlopt(p, z, a.budget, m == 3 ? NLOPT_LD_SLSQP : NLOPT_LD_MMA);
      }
      tallies[m].ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      tallies[m].overran = tallies[m].ms.back() > 5000 * a.budget;
      if (stopped && !z.empty() && max_curvature(z) <= 1.01 / a.radius) ++tallies[m].solved;
    }
  }
  std::printf(
      "%zu raw demo plans (seed %llu, %zu points in all), R = %.3g m, budget %.3g s a plan\n\n",
      planned, static_cast<unsigned long long>(a.seed), points, a.radius, a.budget);
  std::printf(
      "| method | within 1/R + 1 %% | time a plan, median | plans run |\n|---|---|---|---|\n");
  for (const Tally& t : tallies)
    std::printf("| %s | %zu / %zu | %.2f ms | %zu |\n", t.name, t.solved, planned, median(t.ms),
                t.ms.size());
  return 0;
}
