#pragma once
/// @file joint_program.h
/// The joint program of model §5: hub and spoke ends move as well as the radii (numbers only; the
/// geometry that makes the cells, and the exact check of the answer, live in roadmap/).
#include <array>
#include <string>
#include <vector>

#include "speed_program.h"

namespace guardspeed::solvers {

/// A convex cell given by half-planes a.x <= c.
struct Cell {
  std::vector<std::array<double, 3>> halfplanes;  ///< (a_x, a_y, c)
};

/// min over hub h, spoke ends b_j and radii r of max_j |h - b_j| / r_j, subject to the radius
/// constraints of `radii` (its d is ignored), b_j in end_cells[j], h in every hub cell.
struct JointProgram {
  SpeedProgram radii;               ///< clearances and pairs; d is recomputed from h and b
  std::array<double, 2> hub{};      ///< start: the fixed roadmap's hub
  std::vector<std::array<double, 2>> ends;  ///< start: the fixed roadmap's spoke ends
  std::vector<Cell> end_cells;      ///< one per spoke
  std::vector<Cell> hub_cells;
};

struct JointSolution {
  std::array<double, 2> hub{};
  std::vector<std::array<double, 2>> ends;
  std::vector<double> radii;
  double ratio = 0;  ///< max_j |h - b_j| / r_j at the returned point
  SolveStatus status = SolveStatus::kOptimal;
  std::string message, solver;
};

/// Ipopt (limited-memory Hessian) from the start point.
JointSolution solve_joint_ipopt(const JointProgram& program);
/// NLopt SLSQP from the start point, as a cross-check.
JointSolution solve_joint_nlopt(const JointProgram& program);

}  // namespace guardspeed::solvers
