#include "speed_program.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "error.h"
#include "geometry/exact_geometry.h"
#include "ipopt_solver.h"
#include "nlopt_solver.h"

namespace guardspeed::solvers {

SpeedProgram make_speed_program(const std::vector<Point>& points, const std::vector<int>& reflex,
                                const Roadmap& roadmap, double evader_speed) {
  return make_speed_program(CornerDistances(points, reflex), roadmap, evader_speed);
}

CornerDistances::CornerDistances(const std::vector<Point>& points, const std::vector<int>& reflex)
    : reflex_(reflex), d_(reflex.size() * reflex.size(), 0) {
  const std::size_t m = reflex.size();
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      d_[a * m + b] = d_[b * m + a] = segment_length(points[reflex[a]], points[reflex[b]]);
}

int CornerDistances::index(int corner) const {
  const auto it = std::find(reflex_.begin(), reflex_.end(), corner);
  if (it == reflex_.end()) throw std::invalid_argument("CornerDistances: not a reflex vertex of the piece");
  return static_cast<int>(it - reflex_.begin());
}

double CornerDistances::between(int a, int b) const {
  return d_[static_cast<std::size_t>(index(a)) * reflex_.size() + static_cast<std::size_t>(index(b))];
}

SpeedProgram make_speed_program(const CornerDistances& distances, const Roadmap& roadmap, double evader_speed) {
  SpeedProgram p;
  p.evader_speed = evader_speed;
  const std::vector<int>& reflex = distances.reflex();
  for (const Spoke& s : roadmap.spokes) {
    p.d.push_back(s.path.length);
    p.corners.push_back(s.corner);
    double c = std::numeric_limits<double>::infinity();
    for (int k : reflex)
      if (k != s.corner) c = std::min(c, distances.between(s.corner, k));
    p.clearance.push_back(c);
  }
  for (int j = 0; j < p.size(); ++j)
    for (int k = j + 1; k < p.size(); ++k) p.pairs.push_back({j, k, distances.between(p.corners[j], p.corners[k])});
  return p;
}

SpeedSolution solve_closed_form(const SpeedProgram& p) {
  SpeedSolution s;
  s.solver = "closed-form";
  double ratio = 0;
  for (int j = 0; j < p.size(); ++j) ratio = std::max(ratio, p.d[j] / p.clearance[j]);
  for (const auto& q : p.pairs) ratio = std::max(ratio, (p.d[q.j] + p.d[q.k]) / q.o);
  s.ratio = ratio;
  for (int j = 0; j < p.size(); ++j) s.radii.push_back(ratio > 0 ? p.d[j] / ratio : p.clearance[j]);
  s.binding = binding_constraints(p, s.radii);
  return s;
}

std::string constraint_violation(const SpeedProgram& p, const std::vector<double>& r, double tol) {
  if (static_cast<int>(r.size()) != p.size()) return "wrong number of radii";
  for (int j = 0; j < p.size(); ++j) {
    if (!(r[j] > 0) || !std::isfinite(r[j])) return "r" + std::to_string(j + 1) + " > 0";
    if (r[j] > p.clearance[j] * (1 + tol)) return "r" + std::to_string(j + 1) + " <= clearance";
  }
  for (const auto& q : p.pairs)
    if (r[q.j] + r[q.k] > q.o * (1 + tol))
      return "r" + std::to_string(q.j + 1) + "+r" + std::to_string(q.k + 1) + " <= o";
  return "";
}

std::vector<std::string> binding_constraints(const SpeedProgram& p, const std::vector<double>& r, double tol) {
  std::vector<std::string> out;
  auto tight = [&](double lhs, double rhs) { return lhs >= rhs * (1 - tol); };
  // Only constraints on a spoke that attains the maximum of d_j / r_j limit the ratio.
  double ratio = 0;
  for (int j = 0; j < p.size(); ++j) ratio = std::max(ratio, p.d[j] / r[j]);
  auto limiting = [&](int j) { return p.d[j] / r[j] >= ratio * (1 - tol); };
  for (int j = 0; j < p.size(); ++j)
    if (limiting(j) && tight(r[j], p.clearance[j]))
      out.push_back("r" + std::to_string(j + 1) + "<=clearance" + std::to_string(j + 1));
  for (const auto& q : p.pairs)
    if ((limiting(q.j) || limiting(q.k)) && tight(r[q.j] + r[q.k], q.o))
      out.push_back("r" + std::to_string(q.j + 1) + "+r" + std::to_string(q.k + 1) + "<=o" +
                    std::to_string(q.j + 1) + std::to_string(q.k + 1));
  return out;
}

SpeedSolution solve_speed(const SpeedProgram& program, SolverKind kind) {
  if (program.size() == 0) {
    SpeedSolution s;
    s.solver = solver_name(kind);
    return s;  // no spoke: the guard never moves
  }
  switch (kind) {
    case SolverKind::kClosedForm: return solve_closed_form(program);
    case SolverKind::kIpopt: return solve_ipopt(program);
    default: return solve_nlopt(program, kind);
  }
}

SolverKind parse_solver_name(const std::string& name) {
  if (name == "closed-form") return SolverKind::kClosedForm;
  if (name == "ipopt") return SolverKind::kIpopt;
  if (name == "nlopt-slsqp") return SolverKind::kNloptSlsqp;
  if (name == "nlopt-cobyla") return SolverKind::kNloptCobyla;
  if (name == "nlopt-ccsaq") return SolverKind::kNloptCcsaq;
  if (name == "nlopt-auglag") return SolverKind::kNloptAuglag;
  throw Error("unknown solver '" + name +
              "' (expected closed-form, ipopt, nlopt-slsqp, nlopt-cobyla, nlopt-ccsaq or nlopt-auglag)");
}

std::string solver_name(SolverKind kind) {
  switch (kind) {
    case SolverKind::kClosedForm: return "closed-form";
    case SolverKind::kIpopt: return "ipopt";
    case SolverKind::kNloptSlsqp: return "nlopt-slsqp";
    case SolverKind::kNloptCobyla: return "nlopt-cobyla";
    case SolverKind::kNloptCcsaq: return "nlopt-ccsaq";
    case SolverKind::kNloptAuglag: return "nlopt-auglag";
  }
  return "?";
}

std::string status_name(SolveStatus status) {
  switch (status) {
    case SolveStatus::kOptimal: return "optimal";
    case SolveStatus::kNotConverged: return "not-converged";
    case SolveStatus::kConstraintViolated: return "constraint-violated";
    case SolveStatus::kFailed: return "failed";
  }
  return "?";
}

}  // namespace guardspeed::solvers
