#include "geodesic.h"

#include <cmath>
#include <limits>

#include "exact_geometry.h"

namespace guardspeed::roadmap {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Candidate points of `region` nearest `from` locally: its vertices and the feet of
/// perpendiculars from `from` on its edges.
std::vector<Point> approach_candidates(const std::vector<Point>& region, const Point& from) {
  std::vector<Point> out(region.begin(), region.end());
  if (region.size() >= 2)
    for (std::size_t k = 0; k < region.size(); ++k)
      out.push_back(nearest_on_segment(region[k], region[(k + 1) % region.size()], from));
  return out;
}

bool contains(const std::vector<Point>& region, const Point& p) {
  if (region.size() == 1) return region[0] == p;
  return locate_in_polygon(region, p) >= 0;
}

}  // namespace

double segment_length(const Point& a, const Point& b) {
  const double dx = Rational(b.x - a.x).get_d(), dy = Rational(b.y - a.y).get_d();
  return std::hypot(dx, dy);
}

std::optional<Point> common_point(const std::vector<Point>& a, const std::vector<Point>& b) {
  for (const Point& p : a)
    if (contains(b, p)) return p;
  for (const Point& p : b)
    if (contains(a, p)) return p;
  if (a.size() < 3 || b.size() < 3) return std::nullopt;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Point &p = a[i], &q = a[(i + 1) % a.size()], &r = b[j], &s = b[(j + 1) % b.size()];
      if (!segments_intersect(p, q, r, s)) continue;
      // Crossing (touching cases were caught by the containment tests above).
      const Rational ex = q.x - p.x, ey = q.y - p.y, fx = s.x - r.x, fy = s.y - r.y;
      const Rational den = ex * fy - ey * fx;
      if (den == 0) continue;
      const Rational t = ((r.x - p.x) * fy - (r.y - p.y) * fx) / den;
      return Point{p.x + t * ex, p.y + t * ey};
    }
  return std::nullopt;
}

PieceGeodesics::PieceGeodesics(std::vector<Point> ring)
    : ring_(std::move(ring)), filtered_(ring_), m_(static_cast<int>(ring_.size())) {}

void PieceGeodesics::build_vertex_graph() const {
  if (graph_built_) return;
  graph_built_ = true;
  dist_.assign(m_, std::vector<double>(m_, kInf));
  next_.assign(m_, std::vector<int>(m_, -1));
  for (int i = 0; i < m_; ++i) {
    dist_[i][i] = 0;
    next_[i][i] = i;
    for (int j = i + 1; j < m_; ++j)
      if (j == i + 1 || (i == 0 && j == m_ - 1) || visible(ring_[i], ring_[j])) {
        dist_[i][j] = dist_[j][i] = segment_length(ring_[i], ring_[j]);
        next_[i][j] = j;
        next_[j][i] = i;
      }
  }
  for (int k = 0; k < m_; ++k)
    for (int i = 0; i < m_; ++i)
      for (int j = 0; j < m_; ++j)
        if (dist_[i][k] + dist_[k][j] < dist_[i][j]) {
          dist_[i][j] = dist_[i][k] + dist_[k][j];
          next_[i][j] = next_[i][k];
        }
}

bool PieceGeodesics::visible(const Point& a, const Point& b) const {
  return filtered_.contains_segment(a, to_double(a), b, to_double(b));
}

PieceGeodesics::Approach PieceGeodesics::straight_approach(const std::vector<Point>& region,
                                                           const Point& from) const {
  Approach best;
  best.length = kInf;
  if (contains(region, from)) return {0, from, true};
  for (const Point& c : approach_candidates(region, from)) {
    const double len = segment_length(from, c);
    if (len < best.length && visible(from, c)) best = {len, c, true};
  }
  return best;
}

Path PieceGeodesics::shortest_path(const Point& a, const Point& b) const {
  if (a == b) return Path{{a}, 0};
  if (visible(a, b)) return Path{{a, b}, segment_length(a, b)};  // no path is shorter
  return shortest_path(std::vector<Point>{a}, std::vector<Point>{b});
}

Path PieceGeodesics::shortest_path(const std::vector<Point>& a, const std::vector<Point>& b) const {
  if (auto p = common_point(a, b)) return Path{{*p}, 0};
  // Fast path: no path is shorter than the Euclidean distance between the regions, so when the
  // closest pair (compared exactly, by squared distance) sees each other, it is the answer.
  {
    std::optional<std::pair<Point, Point>> closest;
    Rational best2;
    auto consider = [&](const std::vector<Point>& from, const std::vector<Point>& to, bool reversed) {
      for (const Point& p : from)
        for (const Point& c : approach_candidates(to, p)) {
          const Rational dx = c.x - p.x, dy = c.y - p.y, d2 = dx * dx + dy * dy;
          if (!closest || d2 < best2) {
            best2 = d2;
            closest = reversed ? std::make_pair(c, p) : std::make_pair(p, c);
          }
        }
    };
    consider(a, b, false);
    consider(b, a, true);
    if (closest && visible(closest->first, closest->second))
      return Path{{closest->first, closest->second}, segment_length(closest->first, closest->second)};
  }
  build_vertex_graph();
  Path best;
  best.length = kInf;
  // One straight leg: from each vertex of one region to its nearest candidates on the other.
  auto try_direct = [&](const std::vector<Point>& from, const std::vector<Point>& to, bool reversed) {
    for (const Point& p : from)
      for (const Point& c : approach_candidates(to, p)) {
        const double len = segment_length(p, c);
        if (len < best.length && visible(p, c))
          best = reversed ? Path{{c, p}, len} : Path{{p, c}, len};
      }
  };
  try_direct(a, b, false);
  try_direct(b, a, true);
  // Paths that bend at piece vertices: region a -> u -> ... -> w -> region b.
  std::vector<Approach> from_a(m_), to_b(m_);
  for (int u = 0; u < m_; ++u) {
    from_a[u] = straight_approach(a, ring_[u]);
    to_b[u] = straight_approach(b, ring_[u]);
  }
  int best_u = -1, best_w = -1;
  for (int u = 0; u < m_; ++u) {
    if (!from_a[u].ok) continue;
    for (int w = 0; w < m_; ++w) {
      if (!to_b[w].ok || dist_[u][w] == kInf) continue;
      const double len = from_a[u].length + dist_[u][w] + to_b[w].length;
      if (len < best.length - 1e-15 * std::max(1.0, len)) {
        best.length = len;
        best_u = u;
        best_w = w;
      }
    }
  }
  if (best_u >= 0) {
    Path path;
    path.length = best.length;
    path.points.push_back(from_a[best_u].at);
    for (int v = best_u;; v = next_[v][best_w]) {
      if (path.points.back() != ring_[v]) path.points.push_back(ring_[v]);
      if (v == best_w) break;
    }
    if (path.points.back() != to_b[best_w].at) path.points.push_back(to_b[best_w].at);
    best = std::move(path);
  }
  return best;
}

}  // namespace guardspeed::roadmap
