#pragma once
/// @file plan_guards.h
/// Stage 5b, plan: static, mobile or split, for each piece (model §3).
#include <functional>
#include <vector>

#include "types.h"

namespace guardspeed {

/// Plans one piece: `static` (kernel non-empty: one guard at the kernel's centroid; always for
/// the leftover), `split` (9 edges, empty kernel: cut along a diagonal, small side static, big side
/// planned like any piece), `mobile` otherwise (its roadmap is a later stage).
/// Split diagonals, in order of preference: one whose big side has a non-empty kernel (two
/// static guards, no speed needed); then hexagon + pentagon, quadrilateral + septagon, ear +
/// octagon; then the lexicographically smallest diagonal.
PiecePlan plan_piece(const std::vector<Point>& points, const std::vector<int>& cycle);

/// The diagonals of the sub-polygon `cycle`: pairs of positions (i, j), i < j, not adjacent,
/// whose open segment lies in the interior. Exact; O(m^3).
std::vector<std::pair<int, int>> piece_diagonals(const std::vector<Point>& points,
                                                 const std::vector<int>& cycle);

/// The two sides of the diagonal between positions i < j of `cycle`, small side first, each
/// starting at its smallest vertex index.
std::pair<std::vector<int>, std::vector<int>> split_cycle(const std::vector<int>& cycle, int i, int j);

/// The fewest parts with kernels (by `has_kernel`) that `cycle` can be cut into along its
/// diagonals, and the diagonals cut (first the one that splits `cycle`). Sides of at most 5
/// vertices always have a kernel.
void static_parts(const std::vector<Point>& points, const std::vector<int>& cycle,
                  const std::function<bool(const std::vector<int>&)>& has_kernel,
                  std::vector<std::vector<int>>& parts, std::vector<Diagonal>& cuts);

/// A plan of static guards only: one at the kernel, else one per part of static_parts (a split
/// plan). For pieces whose guards must not move (a loop round a hole, docs/holes.md).
PiecePlan plan_static_piece(const std::vector<Point>& points, const std::vector<int>& cycle);

/// Number of guards a plan uses.
int guard_count(const PiecePlan& plan);

std::string plan_kind_name(PlanKind kind);

}  // namespace guardspeed
