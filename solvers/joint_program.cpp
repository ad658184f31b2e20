#include "joint_program.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>

namespace guardspeed::solvers {

namespace {

/// The program in one variable vector x = (h_x, h_y, b_1x, b_1y, ..., r_1 .. r_s, t), scaled by
/// L = max clearance. Constraints, all <= 0:
///   |h - b_j| - t r_j                      (leg j)
///   r_j + r_k - o_jk                       (pairs)
///   a . b_j - c, a . h - c                 (cells)
struct Layout {
  const JointProgram& p;
  int s;
  double scale;
  explicit Layout(const JointProgram& jp) : p(jp), s(jp.radii.size()) {
    scale = *std::max_element(jp.radii.clearance.begin(), jp.radii.clearance.end());
  }
  int n() const { return 2 + 2 * s + s + 1; }
  int hx() const { return 0; }
  int bx(int j) const { return 2 + 2 * j; }
  int r(int j) const { return 2 + 2 * s + j; }
  int t() const { return 2 + 3 * s; }
  struct Row {
    enum Kind { kLeg, kPair, kEnd, kHub } kind;
    int a, b;  // leg: j; pair: index; end: j, halfplane; hub: cell, halfplane
  };
  std::vector<Row> rows() const {
    std::vector<Row> out;
    for (int j = 0; j < s; ++j) out.push_back({Row::kLeg, j, 0});
    for (int q = 0; q < static_cast<int>(p.radii.pairs.size()); ++q) out.push_back({Row::kPair, q, 0});
    for (int j = 0; j < s; ++j)
      for (int h = 0; h < static_cast<int>(p.end_cells[j].halfplanes.size()); ++h) out.push_back({Row::kEnd, j, h});
    for (int c = 0; c < static_cast<int>(p.hub_cells.size()); ++c)
      for (int h = 0; h < static_cast<int>(p.hub_cells[c].halfplanes.size()); ++h) out.push_back({Row::kHub, c, h});
    return out;
  }
  double leg(const double* x, int j) const {
    const double dx = x[hx()] - x[bx(j)], dy = x[hx() + 1] - x[bx(j) + 1];
    return std::sqrt(dx * dx + dy * dy + 1e-24);
  }
  /// Value of row k and its gradient (dense, n entries).
  double eval(const Row& row, const double* x, double* grad) const {
    if (grad) std::fill(grad, grad + n(), 0.0);
    switch (row.kind) {
      case Row::kLeg: {
        const int j = row.a;
        const double d = leg(x, j);
        if (grad) {
          const double ux = (x[hx()] - x[bx(j)]) / d, uy = (x[hx() + 1] - x[bx(j) + 1]) / d;
          grad[hx()] = ux;
          grad[hx() + 1] = uy;
          grad[bx(j)] = -ux;
          grad[bx(j) + 1] = -uy;
          grad[r(j)] = -x[t()];
          grad[t()] = -x[r(j)];
        }
        return d - x[t()] * x[r(j)];
      }
      case Row::kPair: {
        const auto& q = p.radii.pairs[row.a];
        if (grad) grad[r(q.j)] = grad[r(q.k)] = 1;
        return x[r(q.j)] + x[r(q.k)] - q.o / scale;
      }
      case Row::kEnd: {
        const auto& h = p.end_cells[row.a].halfplanes[row.b];
        if (grad) {
          grad[bx(row.a)] = h[0];
          grad[bx(row.a) + 1] = h[1];
        }
        return h[0] * x[bx(row.a)] + h[1] * x[bx(row.a) + 1] - h[2] / scale;
      }
      case Row::kHub: {
        const auto& h = p.hub_cells[row.a].halfplanes[row.b];
        if (grad) {
          grad[hx()] = h[0];
          grad[hx() + 1] = h[1];
        }
        return h[0] * x[hx()] + h[1] * x[hx() + 1] - h[2] / scale;
      }
    }
    return 0;
  }
  std::vector<double> start() const {
    std::vector<double> x(n());
    x[hx()] = p.hub[0] / scale;
    x[hx() + 1] = p.hub[1] / scale;
    double tt = 0;
    for (int j = 0; j < s; ++j) {
      x[bx(j)] = p.ends[j][0] / scale;
      x[bx(j) + 1] = p.ends[j][1] / scale;
      // Radii of the fixed optimum shrunk a little, so the start is strictly feasible.
      x[r(j)] = 0.999 * p.radii.d[j] / std::max(1e-300, p.radii.d[j] > 0 ? solve_closed_form(p.radii).ratio : 1) / scale;
      x[r(j)] = std::max(x[r(j)], 1e-9);
      tt = std::max(tt, leg(x.data(), j) / x[r(j)]);
    }
    x[t()] = 1.001 * tt;
    return x;
  }
  void bounds(std::vector<double>& lo, std::vector<double>& hi) const {
    lo.assign(n(), -HUGE_VAL);
    hi.assign(n(), HUGE_VAL);
    for (int j = 0; j < s; ++j) {
      lo[r(j)] = 1e-9;
      hi[r(j)] = p.radii.clearance[j] / scale;
    }
    lo[t()] = 0;
  }
  JointSolution finish(const std::vector<double>& x, std::string solver, SolveStatus status, std::string message) const {
    JointSolution out;
    out.solver = std::move(solver);
    out.status = status;
    out.message = std::move(message);
    out.hub = {x[hx()] * scale, x[hx() + 1] * scale};
    for (int j = 0; j < s; ++j) {
      out.ends.push_back({x[bx(j)] * scale, x[bx(j) + 1] * scale});
      out.radii.push_back(x[r(j)] * scale);
      out.ratio = std::max(out.ratio, leg(x.data(), j) / x[r(j)]);
    }
    return out;
  }
};

using Ipopt::Index;
using Ipopt::Number;

class JointTnlp : public Ipopt::TNLP {
 public:
  explicit JointTnlp(const Layout& l) : l_(l), rows_(l.rows()) {}
  std::vector<double> x;
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = l_.n();
    m = static_cast<Index>(rows_.size());
    nnz_jac = n * m;  // dense: the program is tiny
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    std::vector<double> lo, hi;
    l_.bounds(lo, hi);
    for (Index i = 0; i < n; ++i) {
      xl[i] = std::isfinite(lo[i]) ? lo[i] : -2e19;
      xu[i] = std::isfinite(hi[i]) ? hi[i] : 2e19;
    }
    for (Index k = 0; k < m; ++k) {
      gl[k] = -2e19;
      gu[k] = 0;
    }
    return true;
  }
  bool get_starting_point(Index, bool, Number* x0, bool, Number*, Number*, Index, bool, Number*) override {
    const auto s = l_.start();
    std::copy(s.begin(), s.end(), x0);
    return true;
  }
  bool eval_f(Index n, const Number* x0, bool, Number& f) override {
    f = x0[n - 1];
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    std::fill(g, g + n, 0.0);
    g[n - 1] = 1;
    return true;
  }
  bool eval_g(Index, const Number* x0, bool, Index m, Number* g) override {
    for (Index k = 0; k < m; ++k) g[k] = l_.eval(rows_[k], x0, nullptr);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x0, bool, Index m, Index, Index* row, Index* col, Number* v) override {
    std::vector<double> grad(n);
    for (Index k = 0; k < m; ++k) {
      if (!v) {
        for (Index i = 0; i < n; ++i) {
          row[k * n + i] = k;
          col[k * n + i] = i;
        }
      } else {
        l_.eval(rows_[k], x0, grad.data());
        std::copy(grad.begin(), grad.end(), v + k * n);
      }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x0, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x.assign(x0, x0 + n);
  }

 private:
  const Layout& l_;
  std::vector<Layout::Row> rows_;
};

struct NloptRow {
  const Layout* l;
  Layout::Row row;
};

double nlopt_objective(unsigned n, const double* x, double* grad, void*) {
  if (grad) {
    std::fill(grad, grad + n, 0.0);
    grad[n - 1] = 1;
  }
  return x[n - 1];
}

double nlopt_row(unsigned, const double* x, double* grad, void* data) {
  const auto* r = static_cast<const NloptRow*>(data);
  return r->l->eval(r->row, x, grad);
}

}  // namespace

JointSolution solve_joint_ipopt(const JointProgram& program) {
  const Layout l(program);
  Ipopt::SmartPtr<JointTnlp> nlp = new JointTnlp(l);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", 1e-10);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  app->Options()->SetIntegerValue("max_iter", 1000);
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    return l.finish(l.start(), "ipopt", SolveStatus::kFailed, "Ipopt did not initialise");
  const Ipopt::ApplicationReturnStatus rc = app->OptimizeTNLP(nlp);
  SolveStatus status = SolveStatus::kOptimal;
  std::string message;
  if (rc != Ipopt::Solve_Succeeded) {
    status = rc == Ipopt::Solved_To_Acceptable_Level || rc == Ipopt::Maximum_Iterations_Exceeded
                 ? SolveStatus::kNotConverged
                 : SolveStatus::kFailed;
    message = "Ipopt status " + std::to_string(static_cast<int>(rc));
  }
  return l.finish(nlp->x.empty() ? l.start() : nlp->x, "ipopt", status, message);
}

JointSolution solve_joint_nlopt(const JointProgram& program) {
  const Layout l(program);
  const unsigned n = static_cast<unsigned>(l.n());
  nlopt::opt opt(nlopt::LD_SLSQP, n);
  std::vector<double> lo, hi;
  l.bounds(lo, hi);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(nlopt_objective, nullptr);
  std::vector<NloptRow> rows;
  for (const auto& r : l.rows()) rows.push_back({&l, r});
  for (auto& r : rows) opt.add_inequality_constraint(nlopt_row, &r, 1e-12);
  opt.set_xtol_rel(1e-12);
  opt.set_maxeval(20000);
  opt.set_maxtime(5.0);
  std::vector<double> x = l.start();
  double f = 0;
  SolveStatus status = SolveStatus::kOptimal;
  std::string message;
  try {
    const nlopt::result rc = opt.optimize(x, f);
    if (rc == nlopt::MAXEVAL_REACHED || rc == nlopt::MAXTIME_REACHED) status = SolveStatus::kNotConverged;
  } catch (const nlopt::roundoff_limited&) {
    status = SolveStatus::kNotConverged;
    message = "NLopt: roundoff limited";
  } catch (const std::exception& e) {
    status = SolveStatus::kFailed;
    message = std::string("NLopt: ") + e.what();
  }
  return l.finish(x, "nlopt-slsqp", status, message);
}

}  // namespace guardspeed::solvers
