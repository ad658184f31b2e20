#include "partition/cut_holes.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "error.h"
#include "partition/partition.h"

namespace guardspeed {

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  bool unite(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent[a] = b;
    return true;
  }
};

/// Neighbour of triangle t across its side k (corners k, k + 1), or -1 on a ring.
std::vector<std::array<int, 3>> neighbours(const Triangulation& tri) {
  std::vector<std::tuple<int, int, int, int>> sides;  // (min, max, t, k)
  const int count = static_cast<int>(tri.triangles.size());
  sides.reserve(3 * static_cast<std::size_t>(count));
  for (int t = 0; t < count; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = tri.triangles[t][k], b = tri.triangles[t][(k + 1) % 3];
      sides.emplace_back(std::min(a, b), std::max(a, b), t, k);
    }
  std::sort(sides.begin(), sides.end());
  std::vector<std::array<int, 3>> out(count, {-1, -1, -1});
  for (std::size_t i = 0; i + 1 < sides.size(); ++i) {
    const auto& [a, b, t, k] = sides[i];
    const auto& [c, d, u, j] = sides[i + 1];
    if (a == c && b == d) {
      out[t][k] = u;
      out[u][j] = t;
      ++i;
    }
  }
  return out;
}

int corner_of(const std::array<int, 3>& triangle, int v) {
  for (int k = 0; k < 3; ++k)
    if (triangle[k] == v) return k;
  throw std::logic_error("cut_holes: vertex not in triangle");
}

}  // namespace

bool passes_a_point_twice(const std::vector<int>& cycle, const std::vector<int>& origin) {
  std::vector<int> o;
  o.reserve(cycle.size());
  for (int v : cycle) o.push_back(origin[v]);
  std::sort(o.begin(), o.end());
  return std::adjacent_find(o.begin(), o.end()) != o.end();
}

int CutPolygon::input_vertices() const {
  int n = static_cast<int>(outer.size());
  for (const auto& h : holes) n += static_cast<int>(h.size());
  return n;
}

CutPolygon cut_holes(const Polygon& polygon, const Triangulation& triangulation, HoleCuts choice) {
  CutPolygon cut;
  cut.choice = choice;
  cut.outer = polygon.vertices;
  cut.holes = polygon.holes;
  std::vector<int> start{0, polygon.size()};
  for (const auto& h : polygon.holes) start.push_back(start.back() + static_cast<int>(h.size()));
  const int n = start.back(), h = static_cast<int>(polygon.holes.size());
  std::vector<const Point*> point(n);
  std::vector<int> next(n);
  for (int r = 0; r + 1 < static_cast<int>(start.size()); ++r) {
    const std::vector<Point>& ring = r == 0 ? polygon.vertices : polygon.holes[r - 1];
    for (int i = start[r]; i < start[r + 1]; ++i) {
      point[i] = &ring[i - start[r]];
      next[i] = i + 1 == start[r + 1] ? start[r] : i + 1;
    }
  }
  const auto& T = triangulation.triangles;
  const int count = static_cast<int>(T.size());
  if (count != n + 2 * h - 2) throw std::logic_error("cut_holes: not a triangulation with holes");
  const std::vector<std::array<int, 3>> nb = neighbours(triangulation);

  // Kruskal, longest diagonals first: the tree keeps long diagonals, the cuts are short.
  struct Dual {
    double length2;
    int a, b, t, k;
  };
  std::vector<Dual> duals;
  for (int t = 0; t < count; ++t)
    for (int k = 0; k < 3; ++k)
      if (nb[t][k] > t) {
        const int a = T[t][k], b = T[t][(k + 1) % 3];
        const PointD p = to_double(*point[a]), q = to_double(*point[b]);
        duals.push_back({(p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y), std::min(a, b), std::max(a, b), t, k});
      }
  const bool longest_first = choice == HoleCuts::kShortest;  // the tree keeps the long diagonals
  std::sort(duals.begin(), duals.end(), [longest_first](const Dual& x, const Dual& y) {
    if (x.length2 != y.length2) return longest_first ? x.length2 > y.length2 : x.length2 < y.length2;
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  UnionFind components(count);
  std::vector<std::array<char, 3>> open(count, {0, 0, 0});  // a tree side: the walk crosses it
  for (const Dual& d : duals) {
    if (components.unite(d.t, nb[d.t][d.k])) {
      open[d.t][d.k] = 1;
      const int u = nb[d.t][d.k];
      for (int j = 0; j < 3; ++j)
        if (nb[u][j] == d.t && std::minmax(T[u][j], T[u][(j + 1) % 3]) == std::minmax(d.a, d.b)) open[u][j] = 1;
    } else {
      cut.cuts.push_back({d.a, d.b});
    }
  }
  if (static_cast<int>(cut.cuts.size()) != h)
    throw std::logic_error("cut_holes: " + std::to_string(cut.cuts.size()) + " cuts for " + std::to_string(h) + " holes");
  std::sort(cut.cuts.begin(), cut.cuts.end(), [](const Diagonal& x, const Diagonal& y) {
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });

  // Walk the boundary of the tree of triangles from the outer ring's edge into vertex 0: each
  // arrival at a vertex is a new cut-polygon vertex, owning the fan of corners swept there.
  int t0 = -1, k0 = -1;
  for (int t = 0; t < count && t0 < 0; ++t)
    for (int k = 0; k < 3; ++k)
      if (T[t][k] == start[1] - 1 && T[t][(k + 1) % 3] == 0) t0 = t, k0 = k;
  if (t0 < 0) throw std::logic_error("cut_holes: the outer ring's last edge is not a triangle side");
  std::vector<std::array<int, 3>> w(count, {-1, -1, -1});
  const int size = n + 2 * h;
  int t = t0, k = k0;
  do {
    const int id = static_cast<int>(cut.origin.size());
    if (id >= size) throw std::logic_error("cut_holes: the boundary walk does not close");
    const int b = T[t][(k + 1) % 3];
    int tt = t, kk = (k + 1) % 3;
    w[tt][kk] = id;
    while (open[tt][kk]) {
      const int u = nb[tt][kk];
      kk = corner_of(T[u], b);
      tt = u;
      w[tt][kk] = id;
    }
    cut.origin.push_back(b);
    t = tt, k = kk;
  } while (!(t == t0 && k == k0));
  if (static_cast<int>(cut.origin.size()) != size)
    throw std::logic_error("cut_holes: the boundary walk has " + std::to_string(cut.origin.size()) + " vertices");
  cut.triangulation.triangles.resize(count);
  for (int u = 0; u < count; ++u)
    for (int j = 0; j < 3; ++j) {
      if (w[u][j] < 0) throw std::logic_error("cut_holes: a corner is on no boundary vertex");
      cut.triangulation.triangles[u][j] = w[u][j];
    }
  cut.polygon.source = polygon.source;
  cut.polygon.frame_exponent = polygon.frame_exponent;
  cut.polygon.vertices.reserve(size);
  for (int v : cut.origin) cut.polygon.vertices.push_back(*point[v]);

  std::map<std::pair<int, int>, int> cut_index;
  for (int c = 0; c < h; ++c) cut_index[{cut.cuts[c].a, cut.cuts[c].b}] = c;
  cut.cut_sides.assign(h, {-1, -1});
  for (int e = 0; e < size; ++e) {
    const int a = cut.origin[e], b = cut.origin[(e + 1) % size];
    if (next[a] == b) continue;  // a ring edge
    const auto it = cut_index.find(std::minmax(a, b));
    if (it == cut_index.end()) throw std::logic_error("cut_holes: a boundary edge is neither a ring edge nor a cut");
    auto& sides = cut.cut_sides[it->second];
    (sides[0] < 0 ? sides[0] : sides[1]) = e;
  }
  return cut;
}

namespace {

bool wraps(const Piece& piece, const std::vector<int>& origin) { return passes_a_point_twice(piece.vertices, origin); }

/// The triangles of `set` reachable from `from` without crossing the side between a and b.
std::vector<int> side_of(const std::vector<int>& set, const Triangulation& tri, int from, int a, int b) {
  const auto shares = [&](int x, int y) {
    int common = 0;
    for (int p : tri.triangles[x])
      for (int q : tri.triangles[y]) common += p == q;
    return common == 2;
  };
  const auto is_cut = [&](int x, int y) {
    int hits = 0;
    for (int p : tri.triangles[x]) hits += p == a || p == b;
    for (int p : tri.triangles[y]) hits += p == a || p == b;
    return hits == 4;
  };
  std::vector<int> out{from}, todo{from};
  while (!todo.empty()) {
    const int x = todo.back();
    todo.pop_back();
    for (int y : set)
      if (std::find(out.begin(), out.end(), y) == out.end() && shares(x, y) && !is_cut(x, y)) {
        out.push_back(y);
        todo.push_back(y);
      }
  }
  return out;
}

void split_until_simple(const Piece& piece, const Triangulation& tri, const std::vector<int>& origin,
                        std::vector<Piece>& out, std::vector<Diagonal>& cuts) {
  if (!wraps(piece, origin)) {
    out.push_back(piece);
    return;
  }
  // Inner diagonals of the piece: sides of its triangles that are not on its boundary.
  const std::vector<int>& v = piece.vertices;
  std::vector<std::pair<int, int>> boundary;
  for (std::size_t e = 0; e < v.size(); ++e) boundary.emplace_back(std::minmax(v[e], v[(e + 1) % v.size()]));
  std::sort(boundary.begin(), boundary.end());
  struct Option {
    bool simple;
    int imbalance;
    int a, b;
    Piece one, two;
  };
  std::optional<Option> best;
  for (int t : piece.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = std::minmax(tri.triangles[t][k], tri.triangles[t][(k + 1) % 3]);
      if (std::binary_search(boundary.begin(), boundary.end(), std::make_pair(a, b))) continue;
      std::vector<int> first = side_of(piece.triangles, tri, t, a, b), second;
      if (first.size() == piece.triangles.size()) continue;
      for (int u : piece.triangles)
        if (std::find(first.begin(), first.end(), u) == first.end()) second.push_back(u);
      Piece one = piece_of_triangles(tri, first), two = piece_of_triangles(tri, second);
      const bool simple = !wraps(one, origin) && !wraps(two, origin);
      const int imbalance = std::abs(static_cast<int>(one.vertices.size()) - static_cast<int>(two.vertices.size()));
      if (!best || std::make_tuple(!simple, imbalance, a, b) < std::make_tuple(!best->simple, best->imbalance, best->a, best->b))
        best = Option{simple, imbalance, a, b, std::move(one), std::move(two)};
    }
  if (!best) throw std::logic_error("split_wrapping_pieces: a wrapping piece has no inner diagonal");
  cuts.push_back({best->a, best->b});
  Piece one = std::move(best->one), two = std::move(best->two);
  if (two.vertices.front() < one.vertices.front()) std::swap(one, two);
  split_until_simple(one, tri, origin, out, cuts);
  split_until_simple(two, tri, origin, out, cuts);
}

}  // namespace

int split_wrapping_pieces(Partition& partition, const Triangulation& triangulation, const std::vector<int>& origin) {
  std::vector<Piece> pieces;
  pieces.reserve(partition.pieces.size());
  const std::size_t before = partition.cuts.size();
  for (const Piece& piece : partition.pieces) split_until_simple(piece, triangulation, origin, pieces, partition.cuts);
  partition.pieces = std::move(pieces);
  return static_cast<int>(partition.cuts.size() - before);
}

std::vector<char> pieces_on_hole_loops(const Partition& partition, const CutPolygon& cut) {
  const int k = static_cast<int>(partition.pieces.size());
  const int size = cut.polygon.size();
  std::map<std::pair<int, int>, int> owner;  // directed piece edge -> piece
  for (int p = 0; p < k; ++p) {
    const std::vector<int>& v = partition.pieces[p].vertices;
    for (std::size_t e = 0; e < v.size(); ++e) owner[{v[e], v[(e + 1) % v.size()]}] = p;
  }
  std::vector<std::pair<int, int>> edges;  // the piece multigraph
  for (const auto& [edge, p] : owner) {
    if (edge.first > edge.second) continue;
    const auto back = owner.find({edge.second, edge.first});
    if (back != owner.end()) edges.emplace_back(p, back->second);
  }
  for (const auto& sides : cut.cut_sides)
    edges.emplace_back(owner.at({sides[0], (sides[0] + 1) % size}), owner.at({sides[1], (sides[1] + 1) % size}));
  std::vector<std::vector<std::pair<int, int>>> adjacent(k);  // (neighbour, edge id)
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    adjacent[edges[e].first].emplace_back(edges[e].second, e);
    adjacent[edges[e].second].emplace_back(edges[e].first, e);
  }
  // Bridges (Tarjan, iteratively): an edge on no cycle. The ends of every other edge lie on a loop.
  std::vector<int> order(k, -1), low(k, 0);
  std::vector<char> bridge(edges.size(), 0), on_loop(k, 0);
  int clock = 0;
  for (int root = 0; root < k; ++root) {
    if (order[root] >= 0) continue;
    std::vector<std::tuple<int, int, std::size_t>> stack{{root, -1, 0}};  // (piece, edge in, next)
    order[root] = low[root] = clock++;
    while (!stack.empty()) {
      auto& [p, in, i] = stack.back();
      if (i < adjacent[p].size()) {
        const auto [q, e] = adjacent[p][i++];
        if (e == in) continue;
        if (order[q] < 0) {
          order[q] = low[q] = clock++;
          stack.emplace_back(q, e, 0);
        } else {
          low[p] = std::min(low[p], order[q]);
        }
      } else {
        const int child = p, edge = in;
        stack.pop_back();
        if (!stack.empty()) {
          const int parent = std::get<0>(stack.back());
          low[parent] = std::min(low[parent], low[child]);
          if (low[child] > order[parent]) bridge[edge] = 1;
        }
      }
    }
  }
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (!bridge[e]) on_loop[edges[e].first] = on_loop[edges[e].second] = 1;
  return on_loop;
}

}  // namespace guardspeed
