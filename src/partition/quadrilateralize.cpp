#include "partition/quadrilateralize.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "error.h"
#include "geometry/exact_geometry.h"

namespace guardspeed {

namespace {

/// Exact orientation of three ring vertices, with their cached doubles as the filter.
struct Orienter {
  const std::vector<Point>& p;
  std::vector<PointD> d;
  explicit Orienter(const std::vector<Point>& ring) : p(ring) {
    d.reserve(ring.size());
    for (const Point& x : ring) d.push_back(to_double(x));
  }
  int operator()(int a, int b, int c) const {
    const int f = orientation_filter(d[a], d[b], d[c]);
    return f != 2 ? f : orientation(p[a], p[b], p[c]);
  }
};

/// The ring's edges in a uniform grid of about n cells over its bounding box: edge k = (k, k + 1)
/// is in every cell its bounding box, widened by `margin`, meets. A segment's candidate blockers
/// are the edges in the cells it crosses, visited from its first end on.
class EdgeGrid {
 public:
  EdgeGrid(const std::vector<PointD>& d, double margin) : d_(d), margin_(margin), stamp_(d.size(), 0) {
    const int n = static_cast<int>(d.size());
    double x1 = d[0].x, y1 = d[0].y;
    x0_ = x1;
    y0_ = y1;
    for (const PointD& p : d) {
      x0_ = std::min(x0_, p.x);
      y0_ = std::min(y0_, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
    g_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(n))));
    cw_ = std::max((x1 - x0_) / g_, 1e-300);
    ch_ = std::max((y1 - y0_) / g_, 1e-300);
    cells_.resize(static_cast<std::size_t>(g_) * g_);
    for (int k = 0; k < n; ++k) {
      const PointD &a = d[k], &b = d[(k + 1) % n];
      for (int c = col(std::min(a.x, b.x) - margin); c <= col(std::max(a.x, b.x) + margin); ++c)
        for (int r = row(std::min(a.y, b.y) - margin); r <= row(std::max(a.y, b.y) + margin); ++r)
          cells_[static_cast<std::size_t>(c) * g_ + r].push_back(k);
    }
  }

  /// Calls blocked(k) once for each edge k near the segment from d[i] to d[j], nearest cells to
  /// d[i] first, until it returns true; returns whether one did.
  template <class F>
  bool any_near(int i, int j, const F& blocked) {
    ++query_;
    const PointD &p = d_[i], &q = d_[j];
    const int c0 = col(p.x - (q.x >= p.x ? margin_ : -margin_)), c1 = col(q.x + (q.x >= p.x ? margin_ : -margin_));
    const int dc = c1 >= c0 ? 1 : -1;
    for (int c = c0;; c += dc) {
      // The segment's y-range over this column (widened), where it crosses it.
      const double cx0 = x0_ + c * cw_ - margin_, cx1 = x0_ + (c + 1) * cw_ + margin_;
      double ya, yb;
      if (q.x == p.x) {
        ya = p.y;
        yb = q.y;
      } else {
        const double xa = std::max(cx0, std::min(p.x, q.x)), xb = std::min(cx1, std::max(p.x, q.x));
        const double slope = (q.y - p.y) / (q.x - p.x);
        ya = p.y + (xa - p.x) * slope;
        yb = p.y + (xb - p.x) * slope;
      }
      const double lo = std::min(ya, yb) - margin_, hi = std::max(ya, yb) + margin_;
      const int r0 = q.y >= p.y ? row(lo) : row(hi), r1 = q.y >= p.y ? row(hi) : row(lo);
      const int dr = r1 >= r0 ? 1 : -1;
      for (int r = r0;; r += dr) {
        for (int k : cells_[static_cast<std::size_t>(c) * g_ + r]) {
          if (stamp_[k] == query_) continue;
          stamp_[k] = query_;
          if (blocked(k)) return true;
        }
        if (r == r1) break;
      }
      if (c == c1) break;
    }
    return false;
  }

 private:
  int col(double x) const { return std::clamp(static_cast<int>(std::floor((x - x0_) / cw_)), 0, g_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - y0_) / ch_)), 0, g_ - 1); }

  const std::vector<PointD>& d_;
  double margin_, x0_ = 0, y0_ = 0, cw_ = 1, ch_ = 1;
  int g_ = 1;
  std::vector<std::vector<int>> cells_;
  std::vector<unsigned> stamp_;
  unsigned query_ = 0;
};

/// The visibility graph of the ring's vertices: edges and diagonals (O'Rourke's in-cone test at
/// both ends, and no contact with any edge not incident to them, the edges near the segment in
/// an EdgeGrid tested first by their bounding boxes, widened by a margin that covers the doubles'
/// rounding, then exactly).
std::vector<std::vector<char>> visibility(const std::vector<Point>& ring, const Orienter& o) {
  const int n = static_cast<int>(ring.size());
  const auto& d = o.d;
  double mag = 0;
  for (const PointD& x : d) mag = std::max({mag, std::fabs(x.x), std::fabs(x.y)});
  // Far wider than the doubles' rounding (2^-52 of the magnitude): the grid only prunes.
  const double margin = 1e-9 * mag + 1e-300;
  std::vector<std::array<double, 4>> box(n);  // edge k = (k, k + 1)
  for (int k = 0; k < n; ++k) {
    const PointD &a = d[k], &b = d[(k + 1) % n];
    box[k] = {std::min(a.x, b.x) - margin, std::min(a.y, b.y) - margin, std::max(a.x, b.x) + margin,
              std::max(a.y, b.y) + margin};
  }
  EdgeGrid grid(d, margin);
  auto prev = [n](int k) { return (k + n - 1) % n; };
  auto next = [n](int k) { return (k + 1) % n; };
  auto in_cone = [&](int i, int j) {
    if (o(prev(i), i, next(i)) >= 0) return o(i, j, prev(i)) > 0 && o(j, i, next(i)) > 0;
    return !(o(i, j, next(i)) >= 0 && o(j, i, prev(i)) >= 0);
  };
  auto touches = [&](int i, int j, int k) {  // closed segments [i, j] and edge k share a point
    const int k1 = next(k);
    const int o1 = o(i, j, k), o2 = o(i, j, k1);
    if (o1 * o2 > 0) return false;
    const int o3 = o(k, k1, i), o4 = o(k, k1, j);
    if (o3 * o4 > 0) return false;
    if (o1 != 0 || o2 != 0) return true;  // crossing, or an end of one on the other
    // Collinear: they touch when an end of one lies on the other.
    return on_segment(ring[i], ring[j], ring[k]) || on_segment(ring[i], ring[j], ring[k1]) ||
           on_segment(ring[k], ring[k1], ring[i]);
  };
  std::vector<std::vector<char>> vis(n, std::vector<char>(n, 0));
  for (int i = 0; i < n; ++i) vis[i][next(i)] = vis[next(i)][i] = 1;
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (!in_cone(i, j) || !in_cone(j, i)) continue;
      const double x0 = std::min(d[i].x, d[j].x), y0 = std::min(d[i].y, d[j].y);
      const double x1 = std::max(d[i].x, d[j].x), y1 = std::max(d[i].y, d[j].y);
      const bool blocked = grid.any_near(i, j, [&](int k) {
        if (box[k][0] > x1 || box[k][2] < x0 || box[k][1] > y1 || box[k][3] < y0) return false;
        const int k1 = next(k);
        if (k == i || k == j || k1 == i || k1 == j) return false;
        return touches(i, j, k);
      });
      if (!blocked) vis[i][j] = vis[j][i] = 1;
    }
  return vis;
}

}  // namespace

bool is_orthogonal(const std::vector<Point>& ring) {
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point &a = ring[k], &b = ring[(k + 1) % n];
    if (a.x != b.x && a.y != b.y) return false;
  }
  return n >= 4;
}

std::vector<std::pair<int, int>> ring_diagonals(const std::vector<Point>& ring) {
  const int n = static_cast<int>(ring.size());
  const Orienter o(ring);
  const std::vector<std::vector<char>> vis = visibility(ring, o);
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j)
      if (vis[i][j] && !(i == 0 && j == n - 1)) out.emplace_back(i, j);
  return out;
}

namespace {

/// Why quadrilateralize() does not take the ring (the Error's message), or nothing when it does.
std::optional<std::string> refusal(const std::vector<Point>& ring, const Orienter& o) {
  const int n = static_cast<int>(ring.size());
  if (!is_orthogonal(ring)) return "the polygon is not orthogonal (an edge is neither horizontal nor vertical)";
  if (n > kMaxQuadrilateralizeVertices)
    return "the orthogonal partition takes at most " + std::to_string(kMaxQuadrilateralizeVertices) +
           " vertices (this polygon has " + std::to_string(n) + ")";
  for (int k = 0; k < n; ++k)
    if (o((k + n - 1) % n, k, (k + 1) % n) == 0)
      return "the orthogonal partition needs a corner at every vertex, and vertex " + std::to_string(k) + " (" +
             ring[k].x.get_str() + ", " + ring[k].y.get_str() + ") is a straight angle";
  return std::nullopt;
}

}  // namespace

bool orthogonal_rule_applies(const std::vector<Point>& ring) { return !refusal(ring, Orienter(ring)); }

std::vector<std::array<int, 4>> quadrilateralize(const std::vector<Point>& ring) {
  const int n = static_cast<int>(ring.size());
  const Orienter o(ring);
  if (auto why = refusal(ring, o)) throw Error(*why);
  const std::vector<std::vector<char>> vis = visibility(ring, o);
  std::vector<std::vector<int>> adj(n);  // visible vertices, increasing
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (vis[i][j]) adj[i].push_back(j);
  // ok[i][j], i < j: the chain i..j closed by the edge or diagonal (i, j) is quadrilateralized.
  std::vector<std::vector<char>> ok(n, std::vector<char>(n, 0));
  // Strictly convex quadrilaterals first; polygons with collinear vertices far apart (von Koch
  // curves, office-like plans) may have no such quadrilateralization (the program is exhaustive),
  // and then one straight angle is allowed.
  bool strict = true;
  auto convex = [&](int i, int a, int b, int j) {
    const int s1 = o(i, a, b), s2 = o(a, b, j), s3 = o(b, j, i), s4 = o(j, i, a);
    if (strict) return s1 > 0 && s2 > 0 && s3 > 0 && s4 > 0;
    return s1 >= 0 && s2 >= 0 && s3 >= 0 && s4 >= 0 && s1 + s2 + s3 + s4 >= 3;
  };
  // The quadrilateral on (i, j) whose three sub-chains are done, if any: {a, b}, or {-1, -1}.
  auto find_quad = [&](int i, int j) -> std::pair<int, int> {
    for (int a : adj[i]) {
      if (a <= i || a >= j) continue;
      if ((a - i) % 2 == 0 || !ok[i][a]) continue;
      for (auto it = std::upper_bound(adj[j].begin(), adj[j].end(), a); it != adj[j].end() && *it < j; ++it) {
        const int b = *it;
        if ((b - a) % 2 == 0 || (j - b) % 2 == 0 || !vis[a][b] || !ok[a][b] || !ok[b][j]) continue;
        if (convex(i, a, b, j)) return {a, b};
      }
    }
    return {-1, -1};
  };
  auto solve = [&] {
    for (auto& row : ok) std::fill(row.begin(), row.end(), 0);
    for (int i = 0; i + 1 < n; ++i) ok[i][i + 1] = 1;
    for (int len = 3; len < n; len += 2)  // chains of len + 1 vertices, an even number
      for (int i = 0; i + len < n; ++i) {
        const int j = i + len;
        if (vis[i][j] && find_quad(i, j).first >= 0) ok[i][j] = 1;
      }
    return n % 2 == 0 && ok[0][n - 1];
  };
  if (!solve()) {
    strict = false;
    if (!solve())
      throw Error("no convex quadrilateralization found for this orthogonal polygon (" + std::to_string(n) +
                  " vertices)");
  }
  std::vector<std::array<int, 4>> quads;
  std::vector<std::pair<int, int>> todo = {{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j == i + 1) continue;
    const auto [a, b] = find_quad(i, j);
    quads.push_back({i, a, b, j});
    todo.push_back({b, j});
    todo.push_back({a, b});
    todo.push_back({i, a});
  }
  return quads;
}

}  // namespace guardspeed
