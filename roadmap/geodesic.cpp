#include "geodesic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "geometry/exact_geometry.h"

namespace guardspeed::roadmap {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Floating-point distances (distance, distance_to_segment), to rule candidates out before any
// exact construction.
//
// Error bound. Let M be the largest magnitude of any coordinate involved, in the normal range.
// Each double is within 2^-52 M of its rational (GMP truncates), and the distance from a point
// to a segment moves by at most |dp| + max(|da|, |db|) when its inputs move, so rounding the
// inputs changes it by less than 3 * 2^-52 M. Evaluating it in floating point (clamped foot of
// the perpendicular, then hypot) adds less than 25 * 2^-52 M: the foot's parameter error times
// the edge length is bounded by a few roundings of |p - a| <= 3M, because the difference b - a
// is computed with relative error 2^-53. kDistanceSlack = 64 leaves more than a factor 2.
constexpr double kDistanceSlack = 64 * 0x1p-52;

double magnitude(const std::vector<PointD>& pts) {
  double m = 0;
  for (const PointD& p : pts) m = std::max({m, std::fabs(p.x), std::fabs(p.y)});
  return m;
}

/// The error bound of the floating-point distances among points of magnitude at most m, or
/// infinity (rule nothing out) outside the normal range.
double distance_error(double m) { return m > 1e-100 && m < 1e100 ? kDistanceSlack * m : kInf; }

/// A region (a point, or a closed polygon) with its doubles. Its candidates for the point
/// nearest some p: its vertices c < size(), then for c >= size() the foot of the perpendicular
/// from p on edge c - size() (clamped to the edge).
struct Region {
  explicit Region(const std::vector<Point>& points) : pts(points) {
    d.reserve(pts.size());
    for (const Point& p : pts) d.push_back(to_double(p));
  }
  bool contains(const Point& p, const PointD& pd) const {
    if (pts.size() == 1) return pts[0] == p;
    return locate_in_polygon(pts, d, p, pd) >= 0;
  }
  std::size_t size() const { return pts.size(); }
  /// The floating-point distance from p to candidate c (within distance_error of the exact one).
  double candidate_distance(const PointD& p, std::size_t c) const {
    if (c < size()) return distance(p, d[c]);
    const std::size_t k = c - size();
    return distance_to_segment(d[k], d[(k + 1) % size()], p);
  }
  std::size_t candidates() const { return size() >= 2 ? 2 * size() : size(); }
  /// For an edge candidate c: the vertex its foot certainly clamps to (decided by the dot-product
  /// filter, from the doubles: nearest_on_segment returns that end exactly then), else -1.
  int clamped_to(const PointD& fromd, std::size_t c) const {
    if (c < size()) return static_cast<int>(c);
    const std::size_t k = c - size(), k1 = (k + 1) % size();
    if (dot_sign_filter(d[k], d[k1], fromd) == -1) return static_cast<int>(k);
    if (dot_sign_filter(d[k1], d[k], fromd) == -1) return static_cast<int>(k1);
    return -1;
  }
  /// The squared distance from `from` to candidate c, exactly, without building the candidate;
  /// a vertex's is computed once in `memo` (per `from`), and an edge whose foot clamps to a
  /// vertex takes that vertex's.
  const Rational& candidate_squared_distance(const Point& from, const PointD& fromd, std::size_t c,
                                             std::vector<std::optional<Rational>>& memo) const {
    const int v = clamped_to(fromd, c);
    if (v >= 0) {
      if (!memo[v]) {
        const Rational dx = pts[v].x - from.x, dy = pts[v].y - from.y;
        memo[v] = dx * dx + dy * dy;
      }
      return *memo[v];
    }
    const std::size_t k = c - size();
    memo_edge = squared_distance_to_segment(pts[k], pts[(k + 1) % size()], from);
    return memo_edge;
  }
  /// Candidate c for the point `from` (doubles fromd), exactly.
  Point candidate(const Point& from, const PointD& fromd, std::size_t c) const {
    const int v = clamped_to(fromd, c);
    if (v >= 0) return pts[v];
    const std::size_t k = c - size();
    return nearest_on_segment(pts[k], pts[(k + 1) % size()], from);
  }

  const std::vector<Point>& pts;
  std::vector<PointD> d;
  mutable Rational memo_edge;  // scratch for candidate_squared_distance
};

/// A common point of two regions (see common_point), with their cached doubles in the
/// containment tests.
std::optional<Point> common_point_of(const Region& ra, const Region& rb) {
  const std::vector<Point> &a = ra.pts, &b = rb.pts;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (rb.contains(a[i], ra.d[i])) return a[i];
  for (std::size_t j = 0; j < b.size(); ++j)
    if (ra.contains(b[j], rb.d[j])) return b[j];
  if (a.size() < 3 || b.size() < 3) return std::nullopt;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) {
      const std::size_t i1 = (i + 1) % a.size(), j1 = (j + 1) % b.size();
      const Point &p = a[i], &q = a[i1], &r = b[j], &s = b[j1];
      if (!segments_intersect(p, ra.d[i], q, ra.d[i1], r, rb.d[j], s, rb.d[j1])) continue;
      // Crossing (touching cases were caught by the containment tests above).
      const Rational ex = q.x - p.x, ey = q.y - p.y, fx = s.x - r.x, fy = s.y - r.y;
      const Rational den = ex * fy - ey * fx;
      if (den == 0) continue;
      const Rational t = ((r.x - p.x) * fy - (r.y - p.y) * fx) / den;
      return Point{p.x + t * ex, p.y + t * ey};
    }
  return std::nullopt;
}

struct Approach {
  double length = 0;
  Point at;  ///< the point of the region reached
  bool ok = false;
};

/// The nearest point of `region` visible from vertex u of `piece` along one straight segment.
Approach straight_approach(const FilteredRing& piece, const Region& region, int u) {
  const Point& from = piece.points()[u];
  const PointD& fd = piece.points_d()[u];
  if (region.contains(from, fd)) return {0, from, true};
  const double err = distance_error(std::max({magnitude(region.d), std::fabs(fd.x), std::fabs(fd.y)}));
  Approach best;
  best.length = kInf;
  // Nearest candidates first, so that the first visible one bounds the rest: a candidate is not
  // built exactly when it is certainly no nearer than the best so far. Equal lengths go to the
  // lower candidate index, as in index order.
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(region.candidates());
  for (std::size_t c = 0; c < region.candidates(); ++c) order.emplace_back(region.candidate_distance(fd, c), c);
  std::sort(order.begin(), order.end());
  std::size_t best_c = 0;
  for (const auto& [d, c] : order) {
    if (d - err > best.length * (1 + 0x1p-38)) break;
    const Point p = region.candidate(from, fd, c);
    const PointD pd = to_double(p);
    const double len = segment_length(from, fd, p, pd);
    if ((len < best.length || (len == best.length && c < best_c)) && piece.contains_segment(from, fd, p, pd)) {
      best = {len, p, true};
      best_c = c;
    }
  }
  return best;
}

}  // namespace

std::optional<Point> common_point(const std::vector<Point>& a, const std::vector<Point>& b) {
  return common_point_of(Region(a), Region(b));
}

PieceGeodesics::PieceGeodesics(std::vector<Point> ring)
    : filtered_(std::move(ring)), m_(static_cast<int>(filtered_.points().size())) {}

void PieceGeodesics::build_vertex_graph() const {
  if (graph_built_) return;
  graph_built_ = true;
  const std::vector<Point>& ring = filtered_.points();
  const std::vector<PointD>& rd = filtered_.points_d();
  dist_.assign(m_, std::vector<double>(m_, kInf));
  next_.assign(m_, std::vector<int>(m_, -1));
  for (int i = 0; i < m_; ++i) {
    dist_[i][i] = 0;
    next_[i][i] = i;
    for (int j = i + 1; j < m_; ++j)
      if (j == i + 1 || (i == 0 && j == m_ - 1) || filtered_.contains_segment(ring[i], rd[i], ring[j], rd[j])) {
        dist_[i][j] = dist_[j][i] = segment_length(ring[i], rd[i], ring[j], rd[j]);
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

Path PieceGeodesics::shortest_path(const Point& a, const Point& b) const {
  if (a == b) return Path{{a}, 0};
  const PointD ad = to_double(a), bd = to_double(b);
  if (filtered_.contains_segment(a, ad, b, bd)) return Path{{a, b}, segment_length(a, ad, b, bd)};  // no path is shorter
  return shortest_path(std::vector<Point>{a}, std::vector<Point>{b});
}

Path PieceGeodesics::shortest_path(const std::vector<Point>& a, const std::vector<Point>& b) const {
  const Region ra(a), rb(b);
  if (auto p = common_point_of(ra, rb)) return Path{{*p}, 0};
  const double err = distance_error(std::max(magnitude(ra.d), magnitude(rb.d)));
  // Fast path: no path is shorter than the Euclidean distance between the regions, so when the
  // closest pair (compared exactly, by squared distance) sees each other, it is the answer.
  // Candidates whose floating-point distance exceeds the smallest by more than twice the error
  // bound cannot be the closest, and are never built exactly.
  {
    double nearest = kInf;
    for (const auto& [from, to] : {std::pair{&ra, &rb}, std::pair{&rb, &ra}})
      for (const PointD& pd : from->d)
        for (std::size_t c = 0; c < to->candidates(); ++c) nearest = std::min(nearest, to->candidate_distance(pd, c));
    const double cutoff = nearest + 2 * err;
    // The closest (from, vertex i, candidate c), compared by exact squared distance; only the
    // winner's candidate point is built.
    const Region* closest_from = nullptr;
    std::size_t closest_i = 0, closest_c = 0;
    Rational best2;
    std::vector<std::optional<Rational>> memo;
    for (const auto& [from, to] : {std::pair{&ra, &rb}, std::pair{&rb, &ra}})
      for (std::size_t i = 0; i < from->size(); ++i) {
        memo.assign(to->size(), std::nullopt);
        for (std::size_t c = 0; c < to->candidates(); ++c) {
          if (!(to->candidate_distance(from->d[i], c) <= cutoff)) continue;
          const Rational& d2 = to->candidate_squared_distance(from->pts[i], from->d[i], c, memo);
          if (!closest_from || d2 < best2) {
            best2 = d2;
            closest_from = from, closest_i = i, closest_c = c;
          }
        }
      }
    if (closest_from) {
      const Region* to = closest_from == &ra ? &rb : &ra;
      const Point& p = closest_from->pts[closest_i];
      const Point q = to->candidate(p, closest_from->d[closest_i], closest_c);
      const auto [first, second] = closest_from == &ra ? std::pair{p, q} : std::pair{q, p};
      const PointD fd = to_double(first), sd = to_double(second);
      if (filtered_.contains_segment(first, fd, second, sd)) return Path{{first, second}, segment_length(first, fd, second, sd)};
    }
  }
  build_vertex_graph();
  Path best;
  best.length = kInf;
  // One straight leg: from each vertex of one region to its nearest candidates on the other,
  // nearest first (by floating-point distance), so that the first visible one bounds the rest and
  // farther candidates are never built. The shortest wins, equal lengths going to the first in
  // (region, vertex, candidate) order, as when trying every one in that order.
  {
    struct Leg {
      double distance;
      std::size_t index;  // (region, vertex, candidate) order
      const Region* from;
      std::size_t i, c;
    };
    std::vector<Leg> legs;
    std::size_t index = 0;
    for (const auto& [from, to] : {std::pair{&ra, &rb}, std::pair{&rb, &ra}})
      for (std::size_t i = 0; i < from->size(); ++i)
        for (std::size_t c = 0; c < to->candidates(); ++c)
          legs.push_back({to->candidate_distance(from->d[i], c), index++, from, i, c});
    std::sort(legs.begin(), legs.end(), [](const Leg& x, const Leg& y) {
      return x.distance != y.distance ? x.distance < y.distance : x.index < y.index;
    });
    std::size_t best_index = 0;
    for (const Leg& leg : legs) {
      if (leg.distance - err > best.length * (1 + 0x1p-38)) break;
      const Region* to = leg.from == &ra ? &rb : &ra;
      const Point& p = leg.from->pts[leg.i];
      const Point q = to->candidate(p, leg.from->d[leg.i], leg.c);
      const PointD qd = to_double(q);
      const double len = segment_length(p, leg.from->d[leg.i], q, qd);
      if ((len < best.length || (len == best.length && leg.index < best_index)) &&
          filtered_.contains_segment(p, leg.from->d[leg.i], q, qd)) {
        best = leg.from == &ra ? Path{{p, q}, len} : Path{{q, p}, len};
        best_index = leg.index;
      }
    }
  }
  // Paths that bend at piece vertices: region a -> u -> ... -> w -> region b. The nearest
  // approach from u to a region is at least the floating-point distance from u to it less the
  // error bound (0 when u lies in it), so pairs (u, w) are tried in the order of that bound and
  // approaches are built exactly only for the pairs tried: the shortest bent path, equal lengths
  // going to the lower (u, w).
  const auto bound_to = [&](const Region& r, int u) {
    const PointD& ud = filtered_.points_d()[u];
    if (r.contains(filtered_.points()[u], ud)) return 0.0;
    double d = kInf;
    for (std::size_t c = 0; c < r.candidates(); ++c) d = std::min(d, r.candidate_distance(ud, c));
    return std::max(0.0, d - err);
  };
  std::vector<double> bound_a(m_), bound_b(m_);
  for (int u = 0; u < m_; ++u) bound_a[u] = bound_to(ra, u), bound_b[u] = bound_to(rb, u);
  std::vector<std::pair<double, int>> pairs;  // (bound, u * m + w)
  pairs.reserve(static_cast<std::size_t>(m_) * m_);
  for (int u = 0; u < m_; ++u)
    for (int w = 0; w < m_; ++w)
      if (dist_[u][w] != kInf) pairs.emplace_back(bound_a[u] + dist_[u][w] + bound_b[w], u * m_ + w);
  std::sort(pairs.begin(), pairs.end());
  std::vector<Approach> from_a(m_), to_b(m_);
  std::vector<char> built_a(m_, 0), built_b(m_, 0);
  int best_u = -1, best_w = -1;
  double bent = kInf;
  for (const auto& [bound, uw] : pairs) {
    if (bound * (1 - 0x1p-40) > bent) break;
    const int u = uw / m_, w = uw % m_;
    if (!built_a[u]) from_a[u] = straight_approach(filtered_, ra, u), built_a[u] = 1;
    if (!from_a[u].ok) continue;
    if (!built_b[w]) to_b[w] = straight_approach(filtered_, rb, w), built_b[w] = 1;
    if (!to_b[w].ok) continue;
    const double len = from_a[u].length + dist_[u][w] + to_b[w].length;
    if (len < bent || (len == bent && uw < best_u * m_ + best_w)) bent = len, best_u = u, best_w = w;
  }
  if (best_u >= 0 && !(bent < best.length - 1e-15 * std::max(1.0, bent))) best_u = best_w = -1;
  if (best_u >= 0) best.length = bent;
  if (best_u >= 0) {
    const std::vector<Point>& ring = filtered_.points();
    Path path;
    path.length = best.length;
    path.points.push_back(from_a[best_u].at);
    for (int v = best_u;; v = next_[v][best_w]) {
      if (path.points.back() != ring[v]) path.points.push_back(ring[v]);
      if (v == best_w) break;
    }
    if (path.points.back() != to_b[best_w].at) path.points.push_back(to_b[best_w].at);
    best = std::move(path);
  }
  return best;
}

}  // namespace guardspeed::roadmap
