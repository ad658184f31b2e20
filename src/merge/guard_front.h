#pragma once
/// @file guard_front.h
/// The trade-off a user buys along: fewer guards against a faster (proved) guard speed. Each
/// point of the front is a full plan that `solve --max-speed-ratio R` reproduces.
#include <vector>

#include "plan_types.h"

namespace guardspeed {

/// One plan of the front.
struct FrontPoint {
  double cap = 0;          ///< the --max-speed-ratio that gives this plan
  int guards = 0;          ///< its guard count
  double speed_ratio = 0;  ///< its proved system V_g*/V_e (never above cap)
  int mobile = 0;          ///< how many of its guards move
  int cells = 0;
  bool proved = false;     ///< every cell proved (always, by construction; checked)
  bool static_cover = false;  ///< the static cover (static guards that share what they see)
  bool mixed = false;         ///< a mixed plan: static guards and mobile cells (solve --plan fewest)
};

/// The Pareto front of (guards, proved V_g*/V_e) for the plan `partition` (verified, not merged):
/// merged plans at the caps 0 (all static), the distinct proved speeds of its pieces (at most
/// `max_caps` of them, spread over their range), the partition's own ratio, and no cap (1e12).
/// At cap 0 the static cover competes too (computed as `solve --plan fewest` does, within
/// `options.cover_max_vertices`): `solve --max-speed-ratio 0` delivers the better of the two.
/// Mixed plans (the cover with the merged plan's mobile cells offered, as `solve --plan fewest
/// --max-speed-ratio cap` computes and delivers them) compete at up to `max_mixed` of the caps
/// above 0, spread over them (plans without holes, within `options.cover_max_vertices`).
/// Mixed plans (the cover with the merged plan's mobile cells offered, as `solve --plan fewest
/// --max-speed-ratio cap` computes them) compete at up to `max_mixed` of the caps, spread over
/// them (plans without holes).
/// Only the non-dominated points are kept, fewest guards last.
std::vector<FrontPoint> guard_speed_front(const Report& partition, const SolveOptions& options, int max_caps = 8,
                                          int max_mixed = 4, const ProgressFn& progress = {});

}  // namespace guardspeed
