#include "nlopt_solver.h"

#include <nlopt.hpp>

#include "epigraph.h"

namespace guardspeed::solvers {

namespace {

struct ConstraintData {
  const Epigraph* e;
  bool convex;
  int index;  // < s: the leg constraint of spoke j; >= s: a pair of spokes
};

// Two equivalent forms, each given to the algorithms that handle it:
//  - linear (epigraph.h): variables (r, w), maximise w, d_j w - r_j <= 0. SLSQP, COBYLA and
//    AUGLAG solve it cleanly; on the convex form SLSQP can stall at its start and call it done.
//  - convex: variables (r, t), minimise t, d_j / r_j - t <= 0 (convex for r > 0). CCSAQ needs
//    the convexity: on the linear form it stops at infeasible points.
struct Form {
  const Epigraph* e;
  bool convex;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  const bool convex = static_cast<const Form*>(data)->convex;
  if (grad) {
    std::fill(grad, grad + n, 0.0);
    grad[n - 1] = convex ? 1 : -1;
  }
  return convex ? x[n - 1] : -x[n - 1];
}

double constraint(unsigned n, const double* x, double* grad, void* data) {
  const auto* c = static_cast<const ConstraintData*>(data);
  const Epigraph& e = *c->e;
  if (grad) std::fill(grad, grad + n, 0.0);
  if (c->index < e.s) {
    const int j = c->index;
    if (c->convex) {
      if (grad) {
        grad[j] = -e.d[j] / (x[j] * x[j]);
        grad[n - 1] = -1;
      }
      return e.d[j] / x[j] - x[n - 1];
    }
    if (grad) {
      grad[j] = -1;
      grad[n - 1] = e.d[j];
    }
    return e.d[j] * x[n - 1] - x[j];
  }
  const auto& q = e.pairs[c->index - e.s];
  if (grad) {
    grad[q.j] = 1;
    grad[q.k] = 1;
  }
  return x[q.j] + x[q.k] - q.o;
}

nlopt::algorithm algorithm_of(SolverKind kind) {
  switch (kind) {
    case SolverKind::kNloptSlsqp: return nlopt::LD_SLSQP;
    case SolverKind::kNloptCobyla: return nlopt::LN_COBYLA;
    case SolverKind::kNloptCcsaq: return nlopt::LD_CCSAQ;
    default: return nlopt::AUGLAG;
  }
}

}  // namespace

SpeedSolution solve_nlopt(const SpeedProgram& program, SolverKind kind) {
  const Epigraph e(program);
  const unsigned n = static_cast<unsigned>(e.n());
  nlopt::opt opt(algorithm_of(kind), n);
  std::vector<double> lb(n), ub(n);
  for (int j = 0; j < e.s; ++j) {
    lb[j] = e.lower();
    ub[j] = e.upper[j];
  }
  lb[n - 1] = 0;
  ub[n - 1] = HUGE_VAL;
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  const bool convex = kind == SolverKind::kNloptCcsaq;
  Form form{&e, convex};
  opt.set_min_objective(objective, &form);
  std::vector<ConstraintData> data;
  for (int c = 0; c < e.m(); ++c) data.push_back({&e, convex, c});
  for (auto& c : data) opt.add_inequality_constraint(constraint, &c, 1e-13);
  opt.set_xtol_rel(kind == SolverKind::kNloptCobyla ? 1e-14 : 1e-12);
  // COBYLA converges slowly near the optimum; evaluations cost nanoseconds here. CCSAQ creeps
  // (see README: it stops within about 1e-5 of the optimum on some programs), so it gets a
  // bounded budget and a time backstop: its inner loop can otherwise run away.
  opt.set_maxeval(kind == SolverKind::kNloptCobyla ? 200000 : kind == SolverKind::kNloptCcsaq ? 50000 : 20000);
  opt.set_maxtime(kind == SolverKind::kNloptCcsaq ? 2.0 : 10.0);
  if (kind == SolverKind::kNloptAuglag) {
    nlopt::opt local(nlopt::LD_MMA, n);  // bound-constrained subproblems
    local.set_xtol_rel(1e-14);
    local.set_maxeval(5000);
    opt.set_local_optimizer(local);
  }
  std::vector<double> x = e.start();
  if (convex) x[n - 1] = 1 / x[n - 1];  // t = 1 / w: strictly feasible
  double f = 0;
  SolveStatus status = SolveStatus::kOptimal;
  std::string message;
  try {
    const nlopt::result rc = opt.optimize(x, f);
    if (rc == nlopt::MAXEVAL_REACHED || rc == nlopt::MAXTIME_REACHED) {
      status = SolveStatus::kNotConverged;
      message = "NLopt stopped at its evaluation limit";
    }
  } catch (const nlopt::roundoff_limited&) {
    status = SolveStatus::kNotConverged;  // x holds NLopt's best point, checked below
    message = "NLopt: roundoff limited";
  } catch (const std::exception& ex) {
    status = SolveStatus::kFailed;
    message = std::string("NLopt: ") + ex.what();
  }
  return finish(program, e.radii(x), solver_name(kind), status, message);
}

}  // namespace guardspeed::solvers
