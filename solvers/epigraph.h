#pragma once
// The fixed-roadmap speed program in epigraph form, scaled for the numerical solvers.
// min_r max_j d_j / r_j is min t subject to d_j <= t r_j; with w = 1/t that is
//   variables x = (r_1 .. r_s, w), maximise w
//   subject to  d_j w - r_j <= 0,   r_j + r_k <= o_jk,   lb <= r_j <= clearance_j,   w >= 0,
// a linear program (the bilinear form d_j - t r_j <= 0 stalls CCSA-type methods), with every
// length divided by L = max clearance so that the numbers are of order one.
#include <algorithm>
#include <vector>

#include "speed_program.h"

namespace guardspeed::solvers {

struct Epigraph {
  std::vector<double> d, upper;                  // scaled d_j and clearance_j
  std::vector<SpeedProgram::Pair> pairs;         // scaled o_jk
  double scale = 1;                              // L
  int s = 0;                                     // number of spokes
  int n() const { return s + 1; }
  int m() const { return s + static_cast<int>(pairs.size()); }
  double lower() const { return 1e-9; }

  explicit Epigraph(const SpeedProgram& p) : s(p.size()) {
    scale = *std::max_element(p.clearance.begin(), p.clearance.end());
    for (int j = 0; j < s; ++j) {
      d.push_back(p.d[j] / scale);
      upper.push_back(p.clearance[j] / scale);
    }
    for (auto q : p.pairs) {
      q.o /= scale;
      pairs.push_back(q);
    }
  }

  /// A strictly feasible start: radii at a third of their tightest bound.
  std::vector<double> start() const {
    std::vector<double> x(n());
    double w = 1e300;
    for (int j = 0; j < s; ++j) {
      double b = upper[j];
      for (const auto& q : pairs)
        if (q.j == j || q.k == j) b = std::min(b, q.o / 2);
      x[j] = std::max(b / 3, 2 * lower());
      w = std::min(w, x[j] / d[j]);
    }
    x[s] = 0.99 * w;
    return x;
  }

  /// Radii in the program's units.
  std::vector<double> radii(const std::vector<double>& x) const {
    std::vector<double> r(x.begin(), x.begin() + s);
    for (double& v : r) v *= scale;
    return r;
  }
};

/// The solution for radii found by a numerical solver: the ratio they achieve, their binding
/// constraints, and a status that says whether every constraint really holds.
inline SpeedSolution finish(const SpeedProgram& p, std::vector<double> radii, std::string solver,
                            SolveStatus status, std::string message) {
  SpeedSolution out;
  out.solver = std::move(solver);
  out.status = status;
  out.message = std::move(message);
  out.radii = std::move(radii);
  for (int j = 0; j < p.size(); ++j) out.ratio = std::max(out.ratio, p.d[j] / out.radii[j]);
  const std::string violated = constraint_violation(p, out.radii);
  if (!violated.empty()) {
    out.status = SolveStatus::kConstraintViolated;
    out.message = "reported " + (out.message.empty() ? std::string("success") : out.message) +
                  " but violates " + violated;
  } else {
    out.binding = binding_constraints(p, out.radii);
  }
  return out;
}

}  // namespace guardspeed::solvers
