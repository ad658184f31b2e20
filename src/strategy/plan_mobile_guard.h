#pragma once
/// @file plan_mobile_guard.h
/// The mobile planner (model §4-5): a hub-and-spoke roadmap for a sub-polygon with reflex
/// corners, its speed program solved (closed form, Ipopt or NLopt), optionally the joint program
/// that moves the hub and the spoke ends, and a claimed speed that bounds the exact one.
#include <limits>
#include <vector>

#include "plan_types.h"
#include "types.h"

namespace guardspeed {

/// Roadmap and speed of the mobile sub-polygon `cycle` with geometry `g` (model §4-5).
/// With `give_up_above` finite (closed-form solver, no OMPL, no joint program: what a merge
/// asks), a plan whose speed ratio would exceed it is abandoned as soon as that is certain:
/// its roadmap is then empty and its speed ratio infinite.
/// `star_regions`, when given, are the exact star regions of g.reflex (exact_star_regions, as an
/// AnalysedPiece renders them), not computed again.
MobilePlan plan_mobile_guard(const std::vector<Point>& points, const std::vector<int>& cycle,
                             const PieceGeometry& g, const SolveOptions& options,
                             double give_up_above = std::numeric_limits<double>::infinity(),
                             const std::vector<std::vector<Point>>* star_regions = nullptr);

}  // namespace guardspeed
