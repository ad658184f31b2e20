#pragma once
/// @file star_region.h
/// Stage 5a, analyse: reflex vertices, star regions and kernel of a piece (model §2),
/// with exact predicates and constructions (CGAL Epeck inside the .cpp only).
#include <memory>
#include <vector>

#include "types.h"

namespace guardspeed {

/// Reflex vertices (interior angle > pi, in the piece), the star region of each and the kernel
/// of the sub-polygon `cycle` (counter-clockwise indices into `points`).
///
/// S(O) = Vis(O) ∩ H(e-(O)) ∩ H(e+(O)) comes from an exact angular sweep from O over the cone
/// between the two edge extensions. Each vertex of its boundary is held symbolically (an input
/// vertex, or "ray through a vertex ∩ edge line"), so duplicates and straight runs are removed
/// by combinatorics, not by testing constructed points. It is star-shaped from O, not convex in
/// general. Sets are closed; a star region is the closure of its interior (a zero-width sliver of
/// visibility along a grazing ray has no area and is dropped).
/// The kernel is the intersection of the closed inner half-planes of all edges: a convex polygon,
/// a segment or a point, or empty. It equals the intersection of the star regions.
/// \pre `cycle` is a simple counter-clockwise polygon with >= 3 vertices.
PieceGeometry analyse_piece(const std::vector<Point>& points, const std::vector<int>& cycle);

/// analyse_piece that also keeps what its star regions were computed from, so that their exact
/// boundaries (exact_star_regions of the reflex vertices, in `geometry.reflex` order, the same
/// points) are rendered later without a second sweep, and only if asked for. `points` must
/// outlive it.
class AnalysedPiece {
 public:
  AnalysedPiece(const std::vector<Point>& points, const std::vector<int>& cycle);
  ~AnalysedPiece();
  AnalysedPiece(AnalysedPiece&&) noexcept;
  const PieceGeometry& geometry() const { return geometry_; }
  std::vector<std::vector<Point>> exact_star_regions() const;

 private:
  struct Kept;
  PieceGeometry geometry_;
  std::unique_ptr<Kept> kept_;
};

/// The exact boundary of the star region of the vertex at position `i` of `cycle` (reflex),
/// counter-clockwise, starting at that vertex.
std::vector<Point> exact_star_region(const std::vector<Point>& points, const std::vector<int>& cycle,
                                     int i);
/// exact_star_region for each of `positions` (indices into cycle), the cycle's frame built once.
std::vector<std::vector<Point>> exact_star_regions(const std::vector<Point>& points, const std::vector<int>& cycle,
                                                   const std::vector<int>& positions);

/// True when the kernel of `cycle` is not empty (cheaper than analyse_piece).
bool has_kernel(const std::vector<Point>& points, const std::vector<int>& cycle);

/// The exact kernel of `cycle`, counter-clockwise; empty when the kernel is empty.
std::vector<Point> exact_kernel(const std::vector<Point>& points, const std::vector<int>& cycle);

/// Exact area centroid of a convex polygon; the vertex mean for a degenerate one (area 0).
Point convex_centroid(const std::vector<Point>& convex);

}  // namespace guardspeed
