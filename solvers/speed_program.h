#pragma once
/// @file speed_program.h
/// The speed program of model §5 and what a solver returns.
#include <string>
#include <vector>

#include "types.h"

namespace guardspeed::solvers {

/// min over radii r of max_j d_j / r_j (times V_e), subject to
///   r_j <= clearance_j          (a zone holds no other reflex vertex: min_k |C_j - C_k|)
///   r_j + r_k <= o_jk           (the zones of two spokes do not overlap)
///   r_j > 0.
struct SpeedProgram {
  struct Pair {
    int j, k;
    double o;  ///< |C_j - C_k|
  };
  std::vector<double> d;          ///< spoke (leg) lengths d_j
  std::vector<double> clearance;  ///< min over the piece's other reflex vertices of |C_j - C_k|
  std::vector<Pair> pairs;        ///< one per pair of spokes
  std::vector<int> corners;       ///< polygon-vertex index of each spoke's corner, for reports
  double evader_speed = 1.0;
  int size() const { return static_cast<int>(d.size()); }
};

enum class SolverKind { kClosedForm, kIpopt, kNloptSlsqp, kNloptCobyla, kNloptCcsaq, kNloptAuglag };

enum class SolveStatus {
  kOptimal,             ///< converged, every constraint holds
  kNotConverged,        ///< stopped early (iteration limit, tolerance not reached)
  kConstraintViolated,  ///< reported success, but the point breaks a constraint (checked here)
  kFailed,              ///< the solver reported an error
};

struct SpeedSolution {
  double ratio = 0;                  ///< V_g* / V_e, computed from the radii: max_j d_j / r_j
  std::vector<double> radii;         ///< r_j
  std::vector<std::string> binding;  ///< the constraints tight at the optimum, e.g. "r1+r2<=o12"
  SolveStatus status = SolveStatus::kOptimal;
  std::string message;               ///< solver's own word, when it did not succeed
  std::string solver;
  double guard_speed(double evader_speed) const { return ratio * evader_speed; }
};

/// The program of a roadmap: legs from the spokes, distances between the piece's reflex
/// vertices `reflex` (polygon-vertex indices; Euclidean, as model §5 reads o_ij).
SpeedProgram make_speed_program(const std::vector<Point>& points, const std::vector<int>& reflex,
                                const Roadmap& roadmap, double evader_speed);

/// The distances between every two of a piece's reflex vertices, computed once for the many
/// programs of one piece's candidate roadmaps (the same values make_speed_program computes).
class CornerDistances {
 public:
  CornerDistances(const std::vector<Point>& points, const std::vector<int>& reflex);
  /// |C_a - C_b| for polygon-vertex indices a != b of `reflex`.
  double between(int a, int b) const;
  const std::vector<int>& reflex() const { return reflex_; }

 private:
  std::vector<int> reflex_;
  std::vector<double> d_;  // row-major, reflex_.size() squared
  int index(int corner) const;
};

/// make_speed_program with the distances taken from `distances` (the same program).
SpeedProgram make_speed_program(const CornerDistances& distances, const Roadmap& roadmap, double evader_speed);

/// Solves with the named solver. Never throws for a solver failure: see SpeedSolution::status.
SpeedSolution solve_speed(const SpeedProgram& program, SolverKind kind);

/// The closed form of model §5 (exact optimum of the fixed-roadmap program):
/// V_g*/V_e = max(max_j d_j / clearance_j, max_{j,k} (d_j + d_k) / o_jk), r_j = d_j / ratio.
SpeedSolution solve_closed_form(const SpeedProgram& program);

/// "" when the radii satisfy every constraint to relative tolerance `tol`, otherwise the first
/// violated constraint.
std::string constraint_violation(const SpeedProgram& program, const std::vector<double>& radii,
                                 double tol = 1e-9);

/// The constraints that are tight (to relative `tol`) and limit the ratio.
std::vector<std::string> binding_constraints(const SpeedProgram& program, const std::vector<double>& radii,
                                             double tol = 1e-7);

SolverKind parse_solver_name(const std::string& name);
std::string solver_name(SolverKind kind);
std::string status_name(SolveStatus status);

}  // namespace guardspeed::solvers
