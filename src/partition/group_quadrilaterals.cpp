#include "partition/group_quadrilaterals.h"

#include <algorithm>
#include <map>

namespace guardspeed {

Triangulation split_quadrilaterals(const std::vector<std::array<int, 4>>& quads) {
  Triangulation t;
  t.triangles.reserve(2 * quads.size());
  for (const auto& [i, a, b, j] : quads) {
    t.triangles.push_back({i, a, b});
    t.triangles.push_back({i, b, j});
  }
  return t;
}

std::vector<std::vector<int>> quadrilateral_dual_tree(int n, const std::vector<std::array<int, 4>>& quads) {
  std::map<std::pair<int, int>, std::vector<int>> by_side;
  for (int k = 0; k < static_cast<int>(quads.size()); ++k)
    for (int s = 0; s < 4; ++s) {
      const int u = std::min(quads[k][s], quads[k][(s + 1) % 4]), v = std::max(quads[k][s], quads[k][(s + 1) % 4]);
      if (v - u == 1 || (u == 0 && v == n - 1)) continue;  // a polygon edge
      by_side[{u, v}].push_back(k);
    }
  std::vector<std::vector<int>> adj(quads.size());
  for (const auto& [side, ks] : by_side)
    if (ks.size() == 2) {
      adj[ks[0]].push_back(ks[1]);
      adj[ks[1]].push_back(ks[0]);
    }
  for (auto& a : adj) std::sort(a.begin(), a.end());
  return adj;
}

Partition group_quadrilaterals(int n, const std::vector<std::array<int, 4>>& quads) {
  const int q = static_cast<int>(quads.size());
  const std::vector<std::vector<int>> adj = quadrilateral_dual_tree(n, quads);
  std::vector<std::vector<int>> groups;
  int root = 0;
  for (int k = 0; k < q; ++k)
    if (adj[k].size() <= 1) {
      root = k;
      break;
    }
  // Parents and a pre-order from the root (iterative: trees can be thousands deep).
  std::vector<int> parent(q, -1), order;
  order.reserve(q);
  std::vector<int> stack = {root};
  std::vector<char> seen(q, 0);
  seen[root] = 1;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    order.push_back(v);
    for (auto it = adj[v].rbegin(); it != adj[v].rend(); ++it)
      if (!seen[*it]) {
        seen[*it] = 1;
        parent[*it] = v;
        stack.push_back(*it);
      }
  }
  const bool path = std::all_of(adj.begin(), adj.end(), [](const std::vector<int>& a) { return a.size() <= 2; });
  int remaining = q;
  if (path) {
    // `order` runs along the path from the end `root`; threes from the far end.
    for (int k = q - 1; k >= 2 && remaining > 4; k -= 3) {
      groups.push_back({order[k - 2], order[k - 1], order[k]});
      remaining -= 3;
    }
    std::vector<int> rest(order.begin(), order.begin() + remaining);
    if (!rest.empty()) groups.push_back(rest);
  } else {
    // Post-order is the reverse of the pre-order. size[v]: v's subtree without the parts cut.
    std::vector<int> size(q, 1);
    std::vector<char> taken(q, 0);
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      const int v = *it;
      if (v == root || remaining <= 4) continue;
      if (size[v] >= 2) {
        std::vector<int> group;
        std::vector<int> st = {v};
        while (!st.empty()) {  // v's subtree, without the parts already cut
          const int u = st.back();
          st.pop_back();
          group.push_back(u);
          taken[u] = 1;
          for (int w : adj[u])
            if (w != parent[u] && !taken[w]) st.push_back(w);
        }
        remaining -= static_cast<int>(group.size());
        groups.push_back(group);
      } else {
        size[parent[v]] += size[v];
      }
    }
    std::vector<int> rest;  // what is left: the last group, or the leftover
    for (int k = 0; k < q; ++k)
      if (!taken[k]) rest.push_back(k);
    if (!rest.empty()) groups.push_back(rest);
  }
  Partition p;
  for (std::vector<int>& g : groups) {
    std::sort(g.begin(), g.end());
    Piece piece;
    for (int k : g) {
      piece.vertices.insert(piece.vertices.end(), quads[k].begin(), quads[k].end());
      piece.triangles.push_back(2 * k);
      piece.triangles.push_back(2 * k + 1);
    }
    std::sort(piece.vertices.begin(), piece.vertices.end());
    piece.vertices.erase(std::unique(piece.vertices.begin(), piece.vertices.end()), piece.vertices.end());
    piece.leftover = g.size() == 1;
    p.pieces.push_back(std::move(piece));
  }
  // Cuts: the dual edges between groups.
  std::vector<int> group_of(q, -1);
  for (int g = 0; g < static_cast<int>(groups.size()); ++g)
    for (int k : groups[g]) group_of[k] = g;
  for (int k = 0; k < q; ++k)
    for (int w : adj[k])
      if (k < w && group_of[k] != group_of[w]) {
        std::vector<int> shared;
        for (int x : quads[k])
          if (std::find(quads[w].begin(), quads[w].end(), x) != quads[w].end()) shared.push_back(x);
        if (shared.size() == 2) p.cuts.push_back({std::min(shared[0], shared[1]), std::max(shared[0], shared[1])});
      }
  std::sort(p.cuts.begin(), p.cuts.end(), [](const Diagonal& x, const Diagonal& y) {
    return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b);
  });
  return p;
}

}  // namespace guardspeed
