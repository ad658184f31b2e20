#pragma once
/// @file star_region.h
/// Stage 5a, analyse: reflex vertices, star regions and kernel of a piece (MODEL 2),
/// with exact constructions (CGAL Epeck inside the .cpp only).
#include <vector>

#include "types.h"

namespace guardspeed {

/// Reflex vertices (interior angle > pi, in the piece), the star region of each and the kernel
/// of the sub-polygon `cycle` (counter-clockwise indices into `points`).
///
/// S(O) = Vis(O) ∩ H(e-(O)) ∩ H(e+(O)) is computed by an exact angular sweep from O over the
/// cone between the two edge extensions; it is star-shaped from O, not convex in general.
/// Sets are closed; star regions are reported as the closure of their interior (a zero-width
/// sliver of visibility along a grazing ray has no area and is dropped).
/// The kernel is the intersection of the inner half-planes of all edges (closed), which may be
/// a polygon, a segment or a point; it equals the intersection of the star regions.
/// \pre `cycle` is a simple counter-clockwise polygon with >= 3 vertices.
PieceGeometry analyse_piece(const std::vector<Point>& points, const std::vector<int>& cycle);

/// The star region of the vertex at position `i` of `cycle`, which must be reflex.
StarRegion star_region(const std::vector<Point>& points, const std::vector<int>& cycle, int i);

/// Exact area centroid of a convex polygon; the vertex mean for a degenerate one (area 0).
Point convex_centroid(const std::vector<Point>& convex);

}  // namespace guardspeed
