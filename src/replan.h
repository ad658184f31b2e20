#pragma once
/// @file replan.h
/// Stage 7b, re-plan: a piece whose plan fails verification gets smaller zones (a higher,
/// verified speed) or, where no zone radius verifies, more guards (MODEL 6).
#include "pipeline.h"

namespace guardspeed {

/// Verifies piece `k` of `report` and, when it fails and `replan` is set, re-plans it in place:
/// 1. smaller zones: every radius of the failing guard scaled by one factor s < 1 (halving from
///    1/2 down to 1/1024, then 8 bisection steps, then 5% further in until a ten times denser
///    grid confirms it), speed / s;
/// 2. more guards: cut the failing cell along a diagonal into sides that verify (static where
///    the side has a kernel, else mobile with smaller zones if needed), preferring the lowest
///    speed; recursively where no single cut works (sides of at most 5 vertices are static).
/// Updates the piece's plan, mobile guards, the report's guard count and system speed.
PieceVerification verify_piece(Report& report, int k, const SolveOptions& options);

/// Verifies (and re-plans) every piece; fills report.verification and the totals.
void verify_report(Report& report, const SolveOptions& options, const ProgressFn& progress);

}  // namespace guardspeed
