#pragma once
/// @file quadrilateralize.h
/// Stage 3 for orthogonal polygons (model §7): a convex quadrilateralization by diagonals, which
/// every orthogonal polygon has (Kahn, Klawe and Kleitman).
#include <array>
#include <utility>
#include <vector>

#include "types.h"

namespace guardspeed {

/// Largest polygon quadrilateralize() takes: its visibility step is cubic in the worst case.
constexpr int kMaxQuadrilateralizeVertices = 5000;

/// True when every edge of the ring is horizontal or vertical (exactly).
bool is_orthogonal(const std::vector<Point>& ring);

/// The diagonals of a simple counter-clockwise ring as quadrilateralize() finds them: pairs
/// (i, j), i < j, not adjacent, whose closed segment meets the boundary only at its ends. The
/// same set as piece_diagonals() (plan_guards.h), which is O(n^3); this prunes with a grid.
std::vector<std::pair<int, int>> ring_diagonals(const std::vector<Point>& ring);

/// True when quadrilateralize() takes the ring: orthogonal, a corner (no straight angle) at every
/// vertex, at most kMaxQuadrilateralizeVertices vertices.
bool orthogonal_rule_applies(const std::vector<Point>& ring);

/// A convex quadrilateralization of the counter-clockwise ring by its diagonals: q = (n - 2) / 2
/// quadrilaterals, each four polygon-vertex indices in counter-clockwise order, tiling the
/// polygon; ordered as found from the edge (n - 1, 0) inwards. All are strictly convex when such
/// a quadrilateralization exists; otherwise (collinear vertices far apart, as in von Koch curves)
/// each is convex with at most one straight angle.
///
/// By dynamic programming over the diagonals: the sub-polygon cut off by a diagonal (i, j) (the
/// boundary from i to j, then back along the diagonal) has one exactly when some strictly convex
/// quadrilateral (i, a, b, j), i < a < b < j, has its sides (i, a), (a, b), (b, j) edges or
/// diagonals and the three sub-polygons they cut off have one. Diagonals are exact (closed
/// contacts: a segment through a vertex or along an edge is not one), with floating-point filters.
/// Cost: O(n^2) vertex pairs tested against the edges, then the sum over diagonals (i, j) of
/// deg(i) deg(j) in the visibility graph.
/// @throws Error when the ring is not orthogonal, has a straight angle at a vertex, has more than kMaxQuadrilateralizeVertices
///         vertices, or (which the theorem rules out) no quadrilateralization is found.
std::vector<std::array<int, 4>> quadrilateralize(const std::vector<Point>& ring);

}  // namespace guardspeed
