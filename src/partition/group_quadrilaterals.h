#pragma once
/// @file group_quadrilaterals.h
/// Stage 4 for orthogonal polygons (model §7): groups of 2-4 convex quadrilaterals, each a piece
/// with one guard, compared against floor(n/4).
#include <array>
#include <vector>

#include "types.h"

namespace guardspeed {

/// The triangulation of a quadrilateralization: quadrilateral k = (i, a, b, j) gives triangles
/// 2k = (i, a, b) and 2k + 1 = (i, b, j).
Triangulation split_quadrilaterals(const std::vector<std::array<int, 4>>& quads);

/// The dual tree of a quadrilateralization of an n-gon: quadrilaterals sharing a diagonal.
std::vector<std::vector<int>> quadrilateral_dual_tree(int n, const std::vector<std::array<int, 4>>& quads);

/// Groups the quadrilaterals into pieces (model §7), triangles indexing split_quadrilaterals().
/// - Dual tree a path: groups of three consecutive quadrilaterals from one end.
/// - Otherwise, rooted at its smallest leaf, in post-order: a subtree is cut off as soon as it
///   holds >= 2 quadrilaterals (then it holds 2, 3 or 4, since a node has at most three children).
/// Either way cutting stops once at most 4 quadrilaterals remain: they are the last group, or the
/// leftover when only one remains (`leftover`; a convex quadrilateral, one static guard).
/// \pre `quads` is a quadrilateralization of the n-gon by diagonals (quadrilateralize()).
Partition group_quadrilaterals(int n, const std::vector<std::array<int, 4>>& quads);

}  // namespace guardspeed
