#pragma once
/// @file nlopt_solver.h
/// The speed program solved by NLopt: SLSQP, COBYLA, CCSAQ or AUGLAG (with MMA inside).
#include "speed_program.h"

namespace guardspeed::solvers {

/// Solves with the NLopt algorithm `kind` (an kNlopt* kind). NLopt's SLSQP and COBYLA can report
/// success while breaking a constraint, so the point is checked and the status says so.
SpeedSolution solve_nlopt(const SpeedProgram& program, SolverKind kind);

}  // namespace guardspeed::solvers
