#pragma once
/// @file replan.h
/// Stage 7b, re-plan: a piece whose plan fails verification gets smaller zones (a higher,
/// verified speed) or, where no zone radius verifies, more guards (model §6).
#include <optional>

#include "plan_types.h"
#include "strategy/strategy.h"

namespace guardspeed {

/// Proves every piece of `report` (in parallel) and, where a piece is not proved and `replan`
/// is set, re-plans it in place (in piece order), searching with the prover:
/// 1. smaller zones: every radius of the failing guard scaled by one factor s < 1, the largest
///    the prover accepts to within 0.5% (halving from 1/2 down to 1/1024, then bisection);
///    speed / s;
/// 2. more guards: cut the failing cell along a diagonal into sides that are proved (static
///    where the side has a kernel, else mobile with smaller zones if needed), preferring the
///    lowest speed; recursively where no single cut works (sides of at most 5 vertices are
///    static).
/// Fills report.verification and updates the pieces' plans and mobile guards, the guard count
/// and the system speed; paper_speed_ratio and paper_guards_total (set by solve_polygon) stay.
/// The largest common radius scale s in [1/1024, 1) at which the prover accepts `cell` (every
/// radius times s, its speed over s), to within 0.5%; nullopt when none is.
std::optional<double> largest_proved_radius_scale(const GuardCell& cell, const SolveOptions& options);

void verify_report(Report& report, const SolveOptions& options, const ProgressFn& progress);

}  // namespace guardspeed
