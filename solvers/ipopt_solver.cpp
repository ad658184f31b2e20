#include "ipopt_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include "epigraph.h"

namespace guardspeed::solvers {

namespace {

using Ipopt::Index;
using Ipopt::Number;

/// The epigraph program as an Ipopt TNLP.
class SpeedTnlp : public Ipopt::TNLP {
 public:
  explicit SpeedTnlp(const Epigraph& e) : e_(e) {}
  std::vector<double> x;  // the final point
  Ipopt::SolverReturn status = Ipopt::INTERNAL_ERROR;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = e_.n();
    m = e_.m();
    nnz_jac = 2 * e_.s + 2 * static_cast<Index>(e_.pairs.size());
    nnz_h = 0;  // a linear program
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (int j = 0; j < e_.s; ++j) {
      xl[j] = e_.lower();
      xu[j] = e_.upper[j];
    }
    xl[n - 1] = 0;
    xu[n - 1] = 2e19;
    for (int c = 0; c < m; ++c) gl[c] = -2e19;
    for (int j = 0; j < e_.s; ++j) gu[j] = 0;
    for (std::size_t q = 0; q < e_.pairs.size(); ++q) gu[e_.s + q] = e_.pairs[q].o;
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x0, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x) {
      const auto s = e_.start();
      std::copy(s.begin(), s.end(), x0);
    }
    (void)n;
    return true;
  }
  bool eval_f(Index n, const Number* x0, bool, Number& f) override {
    f = -x0[n - 1];
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    std::fill(g, g + n, 0.0);
    g[n - 1] = -1;
    return true;
  }
  bool eval_g(Index n, const Number* x0, bool, Index, Number* g) override {
    const double w = x0[n - 1];
    for (int j = 0; j < e_.s; ++j) g[j] = e_.d[j] * w - x0[j];
    for (std::size_t q = 0; q < e_.pairs.size(); ++q) g[e_.s + q] = x0[e_.pairs[q].j] + x0[e_.pairs[q].k];
    return true;
  }
  bool eval_jac_g(Index n, const Number* x0, bool, Index, Index, Index* row, Index* col, Number* v) override {
    int k = 0;
    if (!v) {
      for (int j = 0; j < e_.s; ++j) {
        row[k] = j, col[k++] = j;
        row[k] = j, col[k++] = n - 1;
      }
      for (std::size_t q = 0; q < e_.pairs.size(); ++q) {
        row[k] = e_.s + static_cast<Index>(q), col[k++] = e_.pairs[q].j;
        row[k] = e_.s + static_cast<Index>(q), col[k++] = e_.pairs[q].k;
      }
      return true;
    }
    (void)x0;
    for (int j = 0; j < e_.s; ++j) {
      v[k++] = -1;
      v[k++] = e_.d[j];
    }
    for (std::size_t q = 0; q < e_.pairs.size(); ++q) {
      v[k++] = 1;
      v[k++] = 1;
    }
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index, Index*, Index*,
              Number*) override {
    return true;  // the Hessian of the Lagrangian is zero
  }
  void finalize_solution(Ipopt::SolverReturn st, Index n, const Number* x0, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status = st;
    x.assign(x0, x0 + n);
  }

 private:
  const Epigraph& e_;
};

}  // namespace

SpeedSolution solve_ipopt(const SpeedProgram& program) {
  const Epigraph e(program);
  Ipopt::SmartPtr<SpeedTnlp> nlp = new SpeedTnlp(e);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-11);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-12);
  // Ipopt relaxes every bound by 1e-8 by default, so its "optimal" point can break a zone
  // constraint by that much; keep the bounds as stated.
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  app->Options()->SetIntegerValue("max_iter", 500);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("hessian_constant", "yes");
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    return finish(program, std::vector<double>(program.size(), 0.0), "ipopt", SolveStatus::kFailed,
                  "Ipopt did not initialise");
  const Ipopt::ApplicationReturnStatus rc = app->OptimizeTNLP(nlp);
  SolveStatus status = SolveStatus::kOptimal;
  std::string message;
  if (rc == Ipopt::Maximum_Iterations_Exceeded || rc == Ipopt::Solved_To_Acceptable_Level ||
      rc == Ipopt::Restoration_Failed) {
    status = SolveStatus::kNotConverged;
    message = "Ipopt status " + std::to_string(static_cast<int>(rc));
  } else if (rc != Ipopt::Solve_Succeeded) {
    status = SolveStatus::kFailed;
    message = "Ipopt status " + std::to_string(static_cast<int>(rc));
  }
  if (nlp->x.empty()) nlp->x = e.start();
  return finish(program, e.radii(nlp->x), "ipopt", status, message);
}

}  // namespace guardspeed::solvers
