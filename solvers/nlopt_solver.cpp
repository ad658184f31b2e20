#include "nlopt_solver.h"

#include <nlopt.hpp>

#include <cmath>

#include "epigraph.h"

namespace guardspeed::solvers {

namespace {

/// Which form of the program an algorithm gets (see below).
enum class FormKind { kLinear, kLog };

struct ConstraintData {
  const Epigraph* e;
  FormKind form;
  int index;  // < s: the leg constraint of spoke j; >= s: a pair of spokes
};

// Two equivalent forms, each given to the algorithms that handle it:
//  - linear (epigraph.h): variables (r, w), maximise w, d_j w - r_j <= 0. SLSQP, COBYLA and
//    AUGLAG solve it cleanly.
//  - logarithmic: variables (u, tau) with r_j = exp(u_j), t = exp(tau): minimise tau subject to
//    log d_j - u_j - tau <= 0 (linear) and exp(u_j) + exp(u_k) - o_jk <= 0 (convex), a geometric
//    program in convex form. CCSAQ stops at infeasible points on the linear form and creeps
//    toward the optimum on d_j / r_j - t <= 0; on the log form it converges.
struct Form {
  const Epigraph* e;
  FormKind kind;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  const bool log_form = static_cast<const Form*>(data)->kind == FormKind::kLog;
  if (grad) {
    std::fill(grad, grad + n, 0.0);
    grad[n - 1] = log_form ? 1 : -1;
  }
  return log_form ? x[n - 1] : -x[n - 1];
}

double constraint(unsigned n, const double* x, double* grad, void* data) {
  const auto* c = static_cast<const ConstraintData*>(data);
  const Epigraph& e = *c->e;
  const bool log_form = c->form == FormKind::kLog;
  if (grad) std::fill(grad, grad + n, 0.0);
  if (c->index < e.s) {
    const int j = c->index;
    if (log_form) {
      if (grad) {
        grad[j] = -1;
        grad[n - 1] = -1;
      }
      return std::log(e.d[j]) - x[j] - x[n - 1];
    }
    if (grad) {
      grad[j] = -1;
      grad[n - 1] = e.d[j];
    }
    return e.d[j] * x[n - 1] - x[j];
  }
  const auto& q = e.pairs[c->index - e.s];
  if (log_form) {
    const double a = std::exp(x[q.j]), b = std::exp(x[q.k]);
    if (grad) {
      grad[q.j] = a;
      grad[q.k] = b;
    }
    return a + b - q.o;
  }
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
  const FormKind fk = kind == SolverKind::kNloptCcsaq ? FormKind::kLog : FormKind::kLinear;
  const bool log_form = fk == FormKind::kLog;
  std::vector<double> lb(n), ub(n);
  for (int j = 0; j < e.s; ++j) {
    lb[j] = log_form ? std::log(e.lower()) : e.lower();
    ub[j] = log_form ? std::log(e.upper[j]) : e.upper[j];
  }
  lb[n - 1] = log_form ? -60 : 0;
  ub[n - 1] = log_form ? 60 : HUGE_VAL;
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  Form form{&e, fk};
  opt.set_min_objective(objective, &form);
  std::vector<ConstraintData> data;
  for (int c = 0; c < e.m(); ++c) data.push_back({&e, fk, c});
  for (auto& c : data) opt.add_inequality_constraint(constraint, &c, 1e-13);
  opt.set_xtol_rel(kind == SolverKind::kNloptCobyla ? 1e-14 : 1e-12);
  // COBYLA converges slowly near the optimum; evaluations cost nanoseconds here. CCSAQ keeps a
  // bounded budget and a time backstop: on other forms its inner loop could run away.
  opt.set_maxeval(kind == SolverKind::kNloptCobyla ? 200000 : kind == SolverKind::kNloptCcsaq ? 50000 : 20000);
  opt.set_maxtime(kind == SolverKind::kNloptCcsaq ? 2.0 : 10.0);
  if (kind == SolverKind::kNloptAuglag) {
    nlopt::opt local(nlopt::LD_MMA, n);  // bound-constrained subproblems
    local.set_xtol_rel(1e-14);
    local.set_maxeval(5000);
    opt.set_local_optimizer(local);
  }
  std::vector<double> x = e.start();
  if (log_form) {  // the same strictly feasible start, in logarithms
    for (int j = 0; j < e.s; ++j) x[j] = std::log(x[j]);
    x[n - 1] = -std::log(x[n - 1]);
  }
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
  if (log_form)
    for (int j = 0; j < e.s; ++j) x[j] = std::exp(x[j]);
  return finish(program, e.radii(x), solver_name(kind), status, message);
}

}  // namespace guardspeed::solvers
