#pragma once
/// @file cut_holes.h
/// Stage 3b, cut holes: a polygon with h holes becomes one ring by cutting it along h diagonals
/// of its triangulation (docs/holes.md). The dual graph of a triangulation with holes has h
/// independent cycles; the cuts are the dual edges left out of a spanning tree, so the cut
/// polygon's dual graph is a tree and the partition of model §1 runs on it unchanged.
///
/// The cut polygon is weakly simple: its ring of n + 2h vertices passes along both sides of
/// every cut, so the two ends of a cut appear twice (same point, two indices). Every later stage
/// works on pieces, which are kept simple (split_wrapping_pieces), so that no stage ever sees a
/// repeated point in one ring.
#include <array>
#include <vector>

#include "types.h"

namespace guardspeed {

/// Which diagonals cut the holes open: the dual edges left out of a maximum spanning tree by
/// diagonal length (the shortest cuts), or of a minimum one (the longest).
enum class HoleCuts { kShortest, kLongest };

struct CutPolygon {
  /// The cut polygon: vertices in ring order (a repeated point at each cut end), `holes` empty.
  Polygon polygon;
  Triangulation triangulation;  ///< the same triangles, in the cut polygon's numbering
  /// Per cut-polygon vertex: its index in the input numbering (the outer ring's vertices, then
  /// each hole's in order).
  std::vector<int> origin;
  std::vector<Point> outer;               ///< the outer ring, counter-clockwise
  std::vector<std::vector<Point>> holes;  ///< the holes, clockwise
  std::vector<Diagonal> cuts;             ///< the h cut diagonals, input numbering, a < b
  /// Per cut: the two cut-polygon boundary edges along it (edge e runs from vertex e to e + 1).
  std::vector<std::array<int, 2>> cut_sides;
  HoleCuts choice = HoleCuts::kShortest;
  int input_vertices() const;  ///< n: every ring's vertices
};

/// Cuts a validated polygon with holes, triangulated by triangulate_polygon (input numbering),
/// along the shortest diagonals that leave a tree: the dual edges outside a maximum spanning
/// tree by diagonal length (Kruskal), so that each cut is the shortest diagonal of the cycle
/// round its hole that it breaks. Exact combinatorics; O(n log n).
/// \post the cut polygon has n + 2h vertices and n + 2h - 2 triangles; origin maps its ring onto
///       every ring once, plus both ends of each cut once more.
/// With kLongest, the minimum spanning tree instead: each cut is the longest diagonal of its cycle
/// (pieces then fall otherwise round the holes; solve_polygon tries both, docs/holes.md).
CutPolygon cut_holes(const Polygon& polygon, const Triangulation& triangulation,
                     HoleCuts choice = HoleCuts::kShortest);

/// Whether the cycle of cut-polygon vertices passes through one point twice (both copies of a
/// cut's end): such a ring is not simple.
bool passes_a_point_twice(const std::vector<int>& cycle, const std::vector<int>& origin);

/// Splits every piece that passes through one point twice (it holds both sides of a cut, or
/// touches a cut's end from both sides) along an inner diagonal, until none does: pieces stay
/// simple polygons. The new diagonals join partition.cuts; the parts may have 3-5 edges.
/// Returns the number of splits.
int split_wrapping_pieces(Partition& partition, const Triangulation& triangulation, const std::vector<int>& origin);

/// Per piece: true when it lies on a cycle of the piece graph whose edges are the partition's
/// diagonals and the hole cuts (a loop round a hole). Such a piece can be entered from two
/// sides of a hole; model §6's hand-over needs its guards to be static (docs/holes.md).
std::vector<char> pieces_on_hole_loops(const Partition& partition, const CutPolygon& cut);

}  // namespace guardspeed
