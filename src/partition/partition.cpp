#include "partition/partition.h"

#include <algorithm>
#include <tuple>

#include "error.h"

namespace guardspeed {

namespace {

/// The dual tree of a triangulation: neighbour of triangle t across its edge k
/// (edge k joins corners k and k+1), or -1 across a polygon edge.
struct DualTree {
  std::vector<std::array<int, 3>> neighbour;
};

DualTree build_dual_tree(int n, const Triangulation& tri) {
  const int t_count = static_cast<int>(tri.triangles.size());
  if (n < 3 || t_count != n - 2)
    throw Error("not a triangulation: " + std::to_string(t_count) + " triangles for " +
                std::to_string(n) + " vertices (expected n - 2)");
  // Bucket every triangle side by its smaller vertex (a counting sort, linear time), then match
  // the two sides of each diagonal inside its bucket.
  struct Side {
    int other, t, k;
  };
  std::vector<int> start(n + 1, 0);
  for (int t = 0; t < t_count; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = tri.triangles[t][k], b = tri.triangles[t][(k + 1) % 3];
      if (a < 0 || a >= n || b < 0 || b >= n || a == b)
        throw Error("not a triangulation: triangle " + std::to_string(t) + " has a bad vertex");
      ++start[std::min(a, b) + 1];
    }
  for (int v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<Side> sides(start[n]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int t = 0; t < t_count; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = tri.triangles[t][k], b = tri.triangles[t][(k + 1) % 3];
      sides[fill[std::min(a, b)]++] = {std::max(a, b), t, k};
    }
  DualTree dual;
  dual.neighbour.assign(t_count, {-1, -1, -1});
  for (int v = 0; v < n; ++v) {
    auto first = sides.begin() + start[v], last = sides.begin() + start[v + 1];
    std::sort(first, last, [](const Side& x, const Side& y) { return x.other < y.other; });
    for (auto it = first; it != last;) {
      auto run = it;
      while (run != last && run->other == it->other) ++run;
      const long count = run - it;
      const int w = it->other;
      if (count > 2)
        throw Error("not a triangulation: edge " + std::to_string(v) + "-" + std::to_string(w) +
                    " is shared by more than two triangles");
      if (count == 2) {
        dual.neighbour[it->t][it->k] = (it + 1)->t;
        dual.neighbour[(it + 1)->t][(it + 1)->k] = it->t;
      } else if (!(w == v + 1 || (v == 0 && w == n - 1))) {
        throw Error("not a triangulation: " + std::to_string(v) + "-" + std::to_string(w) +
                    " is neither a polygon edge nor shared by two triangles");
      }
      it = run;
    }
  }
  return dual;
}

/// Cuts on the dual tree. `alive[t]` says the triangle is still in the remainder.
class Cutter {
 public:
  Cutter(int n, const Triangulation& tri)
      : tri_(tri), dual_(build_dual_tree(n, tri)), alive_(tri.triangles.size(), true),
        remaining_(static_cast<int>(tri.triangles.size())) {}

  int remaining() const { return remaining_; }

  std::vector<int> leaves() const {
    std::vector<int> out;
    for (int t = 0; t < static_cast<int>(alive_.size()); ++t)
      if (alive_[t] && degree(t) <= 1) out.push_back(t);
    return out;
  }

  /// Post-order rule from a leaf root: cut a subtree as soon as it holds >= 4 triangles
  /// (>= 5 arcs), while the remainder has at least `min_triangles` triangles before the cut.
  /// With `stop_below`, stops as soon as the remainder falls below `min_triangles`.
  void post_order_cuts(int min_triangles, bool stop_below, int root) {
    const int t_count = static_cast<int>(tri_.triangles.size());
    if (root < 0) root = leaves().front();
    if (root >= t_count || degree(root) > 1)
      throw Error("partition: root triangle " + std::to_string(root) + " is not a leaf of the dual tree");
    std::vector<int> parent(t_count, -1), order;
    order.reserve(t_count);
    std::vector<int> stack{root};
    parent[root] = root;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      order.push_back(t);
      for (int u : dual_.neighbour[t])
        if (u >= 0 && parent[u] == -1) {
          parent[u] = t;
          stack.push_back(u);
        }
    }
    std::vector<int> size(t_count, 1);
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      const int t = *it;
      if (t == root) break;
      if (remaining_ < min_triangles) {
        if (stop_below) return;
        size[parent[t]] += size[t];
        continue;
      }
      if (size[t] >= 4) {
        cut_side(t, parent[t]);
      } else {
        size[parent[t]] += size[t];
      }
    }
  }

  /// O'Rourke's rule: while the remainder has >= 10 edges, cut the side with the fewest arcs
  /// >= 5. Ties go to the smaller diagonal, then to the side holding the smaller triangle.
  void fewest_arcs_cuts() {
    while (remaining_ + 2 >= 10) {
      const auto [t, u] = fewest_arcs_side();
      cut_side(t, u);
    }
  }

  /// Builds the partition: cut pieces in cutting order, then the remainder.
  Partition finish() {
    if (remaining_ > 0) {
      int any = -1;
      for (int t = 0; t < static_cast<int>(alive_.size()); ++t)
        if (alive_[t]) {
          any = t;
          break;
        }
      std::vector<int> triangles = collect(any, -1);
      add_piece(std::move(triangles));
    }
    return std::move(partition_);
  }

 private:
  int degree(int t) const {
    int d = 0;
    for (int u : dual_.neighbour[t]) d += u >= 0 && alive_[u];
    return d;
  }

  /// Alive triangles reachable from t without stepping to `blocked`.
  std::vector<int> collect(int t, int blocked) const {
    std::vector<int> out;
    std::vector<std::pair<int, int>> todo{{t, blocked}};  // (triangle, the one we came from)
    while (!todo.empty()) {
      const auto [v, p] = todo.back();
      todo.pop_back();
      out.push_back(v);
      for (int u : dual_.neighbour[v])
        if (u >= 0 && u != p && alive_[u]) todo.emplace_back(u, v);
    }
    return out;
  }

  /// Cuts the diagonal between t and its neighbour u; the piece is t's side.
  void cut_side(int t, int u) {
    int k = 0;
    while (dual_.neighbour[t][k] != u) ++k;
    int a = tri_.triangles[t][k], b = tri_.triangles[t][(k + 1) % 3];
    if (a > b) std::swap(a, b);
    partition_.cuts.push_back({a, b});
    std::vector<int> piece = collect(t, u);
    for (int v : piece) alive_[v] = false;
    remaining_ -= static_cast<int>(piece.size());
    add_piece(std::move(piece));
  }

  std::pair<int, int> fewest_arcs_side() const {
    int root = -1;
    for (int t = 0; t < static_cast<int>(alive_.size()); ++t)
      if (alive_[t]) {
        root = t;
        break;
      }
    // Subtree sizes and smallest triangle index of each subtree, by an explicit DFS.
    const int t_count = static_cast<int>(alive_.size());
    std::vector<int> parent(t_count, -2), order, size(t_count, 1), low(t_count);
    std::vector<int> stack{root};
    parent[root] = -1;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      order.push_back(t);
      for (int u : dual_.neighbour[t])
        if (u >= 0 && alive_[u] && parent[u] == -2) {
          parent[u] = t;
          stack.push_back(u);
        }
    }
    for (int t : order) low[t] = t;
    int global_low = t_count;
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      const int t = *it;
      global_low = std::min(global_low, t);
      if (parent[t] >= 0) {
        size[parent[t]] += size[t];
        low[parent[t]] = std::min(low[parent[t]], low[t]);
      }
    }
    // Candidates: (side size, diagonal, side's smallest triangle) -> (t, u) with t on the side.
    std::tuple<int, int, int, int> best{1 << 30, 0, 0, 0};
    std::pair<int, int> best_side{-1, -1};
    for (int t : order) {
      const int p = parent[t];
      if (p < 0) continue;
      int k = 0;
      while (dual_.neighbour[t][k] != p) ++k;
      int a = tri_.triangles[t][k], b = tri_.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      const int below = size[t], above = remaining_ - size[t];
      // Ties between the two sides of one diagonal: the side holding triangle global_low wins.
      const int above_low = low[t] == global_low ? t_count : global_low;
      const std::tuple<int, int, int, int> sides[2] = {{below, a, b, low[t]},
                                                       {above, a, b, above_low}};
      for (int s = 0; s < 2; ++s) {
        if (std::get<0>(sides[s]) < 4) continue;
        if (sides[s] < best) {
          best = sides[s];
          best_side = s == 0 ? std::make_pair(t, p) : std::make_pair(p, t);
        }
      }
    }
    if (best_side.first < 0) throw Error("partition: no diagonal cuts off 5 or more arcs");
    return best_side;
  }

  void add_piece(std::vector<int> triangles) {
    partition_.pieces.push_back(piece_of_triangles(tri_, std::move(triangles)));
  }

  const Triangulation& tri_;
  DualTree dual_;
  std::vector<bool> alive_;
  int remaining_;
  Partition partition_;
};

}  // namespace

Piece piece_of_triangles(const Triangulation& triangulation, std::vector<int> triangles) {
  std::sort(triangles.begin(), triangles.end());
  // Directed sides of the set, counter-clockwise; the boundary is the sides whose reverse is not
  // there (a diagonal inside the set appears once each way).
  std::vector<std::pair<int, int>> sides;
  sides.reserve(3 * triangles.size());
  for (int t : triangles)
    for (int k = 0; k < 3; ++k)
      sides.emplace_back(triangulation.triangles[t][k], triangulation.triangles[t][(k + 1) % 3]);
  std::sort(sides.begin(), sides.end());
  std::vector<std::pair<int, int>> next;
  for (const auto& [a, b] : sides)
    if (!std::binary_search(sides.begin(), sides.end(), std::make_pair(b, a))) next.emplace_back(a, b);
  Piece piece;
  const int start = next.front().first;
  int v = start;
  do {
    piece.vertices.push_back(v);
    v = std::lower_bound(next.begin(), next.end(), std::make_pair(v, -1))->second;
  } while (v != start && piece.vertices.size() <= next.size());
  piece.triangles = std::move(triangles);
  piece.leftover = piece.vertices.size() <= 5;
  return piece;
}

std::vector<int> dual_tree_leaves(int n, const Triangulation& triangulation) {
  return Cutter(n, triangulation).leaves();
}

Partition partition_polygon(int n, const Triangulation& triangulation, PartitionRule rule,
                            int root_leaf) {
  if (rule == PartitionRule::kOrthogonal)
    throw Error("the orthogonal rule groups quadrilaterals, not triangles (group_quadrilaterals)");
  Cutter cutter(n, triangulation);
  if (n <= 9) return cutter.finish();
  switch (rule) {
    case PartitionRule::kHybrid:
      // Any cut of a polygon with >= 12 edges keeps the bound; only 10-gon -> 9 + 3 and
      // 11-gon -> 9 + 4 break it, and the fewest-arcs rule never makes them.
      cutter.post_order_cuts(10, /*stop_below=*/true, root_leaf);
      cutter.fewest_arcs_cuts();
      break;
    case PartitionRule::kFewestArcs:
      if (n > kMaxFewestArcsVertices)
        throw Error("the fewest-arcs partition rule is quadratic; use it for at most " +
                    std::to_string(kMaxFewestArcsVertices) + " vertices (this polygon has " +
                    std::to_string(n) + "); the hybrid rule has the same guarantee");
      cutter.fewest_arcs_cuts();
      break;
    case PartitionRule::kLeafRooted:
      cutter.post_order_cuts(8, /*stop_below=*/false, root_leaf);
      break;
    case PartitionRule::kOrthogonal:
      break;
  }
  return cutter.finish();
}

int combinatorial_guard_count(const Partition& partition) {
  int count = 0;
  for (const Piece& p : partition.pieces) count += p.vertices.size() == 9 ? 2 : 1;
  return count;
}

PartitionRule parse_partition_rule(const std::string& name) {
  if (name == "hybrid") return PartitionRule::kHybrid;
  if (name == "fewest-arcs") return PartitionRule::kFewestArcs;
  if (name == "leaf-rooted") return PartitionRule::kLeafRooted;
  if (name == "orthogonal") return PartitionRule::kOrthogonal;
  throw Error("unknown partition rule '" + name + "' (expected hybrid, fewest-arcs, leaf-rooted or orthogonal)");
}

std::string partition_rule_name(PartitionRule rule) {
  switch (rule) {
    case PartitionRule::kHybrid: return "hybrid";
    case PartitionRule::kFewestArcs: return "fewest-arcs";
    case PartitionRule::kLeafRooted: return "leaf-rooted";
    case PartitionRule::kOrthogonal: return "orthogonal";
  }
  return "?";
}

}  // namespace guardspeed
