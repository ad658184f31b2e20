#pragma once
/// @file ipopt_solver.h
/// The speed program solved by Ipopt (interior point), epigraph form with exact derivatives.
#include "speed_program.h"

namespace guardspeed::solvers {

/// Solves with Ipopt (tol 1e-10). The returned radii are checked against every constraint.
SpeedSolution solve_ipopt(const SpeedProgram& program);

}  // namespace guardspeed::solvers
