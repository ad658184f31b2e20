#pragma once
/// @file replan.h
/// Stage 7b, re-plan: a piece whose plan fails verification gets smaller zones (a higher,
/// verified speed) or, where no zone radius verifies, more guards (MODEL 6).
#include "pipeline.h"

namespace guardspeed {

/// Verifies every piece of `report` (in parallel) and, where a piece fails and `replan` is set,
/// re-plans it in place (in piece order):
/// 1. smaller zones: every radius of the failing guard scaled by one factor s < 1 (halving from
///    1/2 down to 1/1024, then 8 bisection steps, then 5% further in until a ten times denser
///    grid confirms it), speed / s;
/// 2. more guards: cut the failing cell along a diagonal into sides that verify (static where
///    the side has a kernel, else mobile with smaller zones if needed), preferring the lowest
///    speed; recursively where no single cut works (sides of at most 5 vertices are static).
/// Fills report.verification and updates the pieces' plans and mobile guards, the guard count
/// and the system speed; paper_speed_ratio and paper_guards_total (set by solve_polygon) stay.
void verify_report(Report& report, const SolveOptions& options, const ProgressFn& progress);

}  // namespace guardspeed
