#pragma once
/// @file partition.h
/// Stage 4, partition: cuts a triangulated polygon along diagonals into pieces of 6-9 edges
/// plus at most one leftover of 3-5 edges (model §1).
#include <string>

#include "types.h"

namespace guardspeed {

/// Largest polygon for the quadratic fewest-arcs rule (it is for study; the hybrid rule is linear).
constexpr int kMaxFewestArcsVertices = 20000;

/// The minimal partition of an n-vertex polygon given any triangulation of it.
/// `kHybrid` (default) is linear: the post-order rule while the remainder has >= 12 edges, then
/// the fewest-arcs rule; it keeps n_g < floor(n/3) for every n >= 6 (see README).
/// @param n vertex count of the polygon; triangles index its vertices 0..n-1.
/// @throws Error when `triangulation` is not a triangulation of an n-gon by diagonals, or when
///         the fewest-arcs rule is asked for more than kMaxFewestArcsVertices vertices.
/// \post pieces tile the polygon; every piece but the leftover has 6-9 edges; cuts stop once
///       the remainder has at most 9 edges.
/// @param root_leaf for the post-order rules, the leaf triangle to root the dual tree at
///        (default: the leaf with the smallest index). docs/model.md (worked cases) counts the leaf-rooted rule
///        over every choice of leaf.
Partition partition_polygon(int n, const Triangulation& triangulation,
                            PartitionRule rule = PartitionRule::kHybrid, int root_leaf = -1);

/// The piece made of `triangles` (connected through diagonals): its boundary cycle
/// counter-clockwise from its smallest vertex index, its triangles sorted, `leftover` when it has
/// at most 5 edges.
Piece piece_of_triangles(const Triangulation& triangulation, std::vector<int> triangles);

/// The leaf triangles of the dual tree (at most one neighbour), in increasing order.
std::vector<int> dual_tree_leaves(int n, const Triangulation& triangulation);

/// The guard count of model §3 counted from edge counts alone: one per 6-8-gon and per
/// leftover, two per 9-gon (the upper bound before kernels are looked at).
int combinatorial_guard_count(const Partition& partition);

/// `hybrid`, `fewest-arcs`, `leaf-rooted`.
PartitionRule parse_partition_rule(const std::string& name);
std::string partition_rule_name(PartitionRule rule);

}  // namespace guardspeed
