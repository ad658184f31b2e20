#include "cover/static_cover.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "cover/floor_index.h"
#include "cover/set_cover.h"
#include "cover/visibility_polygon.h"
#include "error.h"
#include "geometry/exact_geometry.h"
#include "parallel_for.h"
#include "stop.h"

namespace guardspeed::cover {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// A convex piece of a proof: its vertices and, per edge, two original points on the edge's
/// line (so that every vertex made by a cut is the meet of two lines through input points, and
/// its numbers stay as short as the inputs').
struct ConvexPiece {
  std::vector<Point> v;
  std::vector<std::array<Point, 2>> line;  // line[i] holds edge v[i] -> v[i + 1]
};

Point intersect_lines(const std::array<Point, 2>& l, const std::array<Point, 2>& m) {
  const Rational dx = l[1].x - l[0].x, dy = l[1].y - l[0].y;
  const Rational ex = m[1].x - m[0].x, ey = m[1].y - m[0].y;
  const Rational d = dx * ey - dy * ex;
  const Rational t = ((m[0].x - l[0].x) * ey - (m[0].y - l[0].y) * ex) / d;
  return {l[0].x + t * dx, l[0].y + t * dy};
}

/// The part of `c` on the side `side` (+1 left, -1 right) of the line a -> b, or nothing when
/// it has no area there.
std::optional<ConvexPiece> clip(const ConvexPiece& c, const std::array<Point, 2>& cut, const std::vector<int>& s, int side) {
  const int m = static_cast<int>(c.v.size());
  ConvexPiece out;
  for (int i = 0; i < m; ++i) {
    const int j = (i + 1) % m;
    const int si = s[i] * side, sj = s[j] * side;
    if (si >= 0) {
      out.v.push_back(c.v[i]);
      out.line.push_back(si == 0 && sj < 0 ? cut : c.line[i]);
      if (si > 0 && sj < 0) {
        out.v.push_back(intersect_lines(cut, c.line[i]));
        out.line.push_back(cut);
      }
    } else if (sj > 0) {
      out.v.push_back(intersect_lines(cut, c.line[i]));
      out.line.push_back(c.line[i]);
    }
  }
  if (out.v.size() < 3) return std::nullopt;
  if (twice_signed_area(out.v) <= 0) return std::nullopt;
  return out;
}

/// Splits c by the line through a and b; pieces without area are dropped.
std::vector<ConvexPiece> split(const ConvexPiece& c, const Point& a, const Point& b) {
  std::vector<int> s(c.v.size());
  bool pos = false, neg = false;
  for (std::size_t i = 0; i < c.v.size(); ++i) {
    s[i] = orientation(a, b, c.v[i]);
    pos = pos || s[i] > 0;
    neg = neg || s[i] < 0;
  }
  if (!pos || !neg) return {c};
  const std::array<Point, 2> cut{a, b};
  std::vector<ConvexPiece> out;
  for (int side : {1, -1})
    if (auto p = clip(c, cut, s, side)) out.push_back(std::move(*p));
  return out;
}

Point centroid(const std::vector<Point>& v) {
  Rational x = 0, y = 0;
  for (const Point& p : v) x += p.x, y += p.y;
  const Rational k(static_cast<long>(v.size()));
  return {x / k, y / k};
}

bool strictly_inside(const std::vector<Point>& convex, const Point& p) {
  for (std::size_t i = 0; i < convex.size(); ++i)
    if (orientation(convex[i], convex[(i + 1) % convex.size()], p) <= 0) return false;
  return true;
}

/// A point strictly inside the convex polygon with short numbers: the centroid's nearest
/// doubles when they stay inside, else the centroid itself.
Point simple_interior_point(const std::vector<Point>& convex) {
  const Point c = centroid(convex);
  const PointD d = nearest_double(c);
  Point r{Rational(d.x), Rational(d.y)};
  if (std::isfinite(d.x) && std::isfinite(d.y) && strictly_inside(convex, r)) return r;
  return c;
}

/// Where pd lies against the ring in doubles: -1 clearly outside, +1 clearly inside, 0 within
/// `margin` of its boundary (decide exactly).
int prefilter(const VisibilityPolygon& vis, const PointD& pd, double margin) {
  if (pd.x < vis.x0 - margin || pd.x > vis.x1 + margin || pd.y < vis.y0 - margin || pd.y > vis.y1 + margin) return -1;
  bool inside = false;
  const std::size_t m = vis.ring_d.size();
  for (std::size_t i = 0, j = m - 1; i < m; j = i++) {
    const PointD &a = vis.ring_d[i], &b = vis.ring_d[j];
    if (distance_to_segment(a, b, pd) <= margin) return 0;
    if ((a.y > pd.y) != (b.y > pd.y) && pd.x < (b.x - a.x) * (pd.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside ? 1 : -1;
}

struct Witness {
  Point p;
  PointD d;
  VisibilityPolygon vis;
  std::vector<int> seers;  // candidates that see p, ascending
  int triangle = -1;
};

/// The proof of one triangle against one set of guards.
struct TriangleProof {
  bool proved = false;
  bool limit = false;
  int tested = 0;  // pieces tried
  std::vector<std::pair<std::vector<Point>, int>> leaves;  // piece, candidate
  std::vector<int> used;                                   // candidates of the leaves, ascending
  std::vector<Point> counterexamples;  // unseen points, one per unseen piece found (a few at most)
};

/// Exact: the closed simple polygons a and b share no point.
bool rings_disjoint(const std::vector<Point>& a, const std::vector<PointD>& ad, const std::vector<Point>& b,
                    const std::vector<PointD>& bd) {
  const std::size_t m = a.size(), k = b.size();
  for (std::size_t i = 0; i < m; ++i) {
    const PointD &p = ad[i], &q = ad[(i + 1) % m];
    const double x0 = std::min(p.x, q.x), x1 = std::max(p.x, q.x), y0 = std::min(p.y, q.y), y1 = std::max(p.y, q.y);
    const double e = 1e-9 * (std::fabs(x0) + std::fabs(x1) + std::fabs(y0) + std::fabs(y1) + 1e-300);
    for (std::size_t j = 0; j < k; ++j) {
      const PointD &r = bd[j], &s = bd[(j + 1) % k];
      if (std::max(r.x, s.x) < x0 - e || std::min(r.x, s.x) > x1 + e || std::max(r.y, s.y) < y0 - e ||
          std::min(r.y, s.y) > y1 + e)
        continue;
      if (segments_intersect(a[i], p, a[(i + 1) % m], q, b[j], r, b[(j + 1) % k], s)) return false;
    }
  }
  // No boundaries meet: disjoint unless one lies inside the other.
  return locate_in_polygon(b, bd, a[0], ad[0]) < 0 && locate_in_polygon(a, ad, b[0], bd[0]) < 0;
}

/// Exact: the patrol on ab (in a floor without holes) sees every point of the convex piece in
/// the way `way`: 0 from a, where it stands at a ((x - a).(b - a) <= 0); 1 from b likewise; 2 from
/// every point of ab; 3 from the foot of the perpendicular, for a piece whose projection lies on
/// ab. A convex hull lies in a floor without holes when its boundary does: for 2 the hull of the
/// piece, a and b (both see the piece whole, and a sees b); for 3 the hull of the piece and its
/// projection [f, h], whose boundary is the piece's edges, [f, h] and sight lines from the piece's
/// corners to f and h: it holds every segment from a point of the piece to its foot.
bool patrol_sees_convex(const FloorIndex& floor, const Point& a, const Point& b, int way, const std::vector<Point>& piece) {
  if (way == 2) return floor.sees_convex(a, piece) && floor.sees_convex(b, piece);
  const Rational ux = b.x - a.x, uy = b.y - a.y, len2 = ux * ux + uy * uy;
  std::vector<Rational> t;
  for (const Point& v : piece) t.push_back((v.x - a.x) * ux + (v.y - a.y) * uy);
  const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
  if (way == 0) return *hi <= 0 && floor.sees_convex(a, piece);
  if (way == 1) return *lo >= len2 && floor.sees_convex(b, piece);
  if (way != 3 || *lo < 0 || *hi > len2) return false;
  for (const Rational* e : {&*lo, &*hi}) {
    const Point f(a.x + *e / len2 * ux, a.y + *e / len2 * uy);
    const PointD fd = to_double(f);
    for (const Point& v : piece)
      if (!floor.sees(f, fd, v, to_double(v))) return false;
  }
  return true;
}

class CoverSolver {
 public:
  CoverSolver(const Polygon& polygon, const Triangulation& triangulation, const StaticCoverOptions& options,
              const CoverProgress& progress, const std::vector<MobileCellOffer>& offers)
      : polygon_(polygon), tri_(triangulation), options_(options), progress_(progress), offers_(offers), floor_(polygon),
        oracle_(polygon), start_(Clock::now()) {
    margin_ = floor_.scale() * 1e-9;
    grid_n_ = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(floor_.size()))), 1, 2048);
    double x1 = -1e300, y1 = -1e300;
    gx0_ = gy0_ = 1e300;
    for (const PointD& p : floor_.vertices_d()) {
      gx0_ = std::min(gx0_, p.x), gy0_ = std::min(gy0_, p.y);
      x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    gcell_ = std::max(x1 - gx0_, y1 - gy0_) / grid_n_ * (1 + 1e-9);
    if (!(gcell_ > 0)) gcell_ = 1;
    grid_.assign(static_cast<std::size_t>(grid_n_) * grid_n_, {});
  }

  StaticCover run();

 private:
  int cell_of(double v, double o) const { return std::clamp(static_cast<int>(std::floor((v - o) / gcell_)), 0, grid_n_ - 1); }
  int add_candidate(const Point& p);
  int add_witness(const Point& p, int triangle);
  TriangleProof prove_triangle(int t, const std::vector<char>& chosen, const std::vector<int>& chosen_list,
                               const std::vector<int>& patrol_list = {}) const;
  bool prove_piece(const ConvexPiece& c, std::vector<int>& local, const std::vector<int>& chosen_list, int depth,
                   TriangleProof& out) const;
  // Patrols in the proof: a guard id g < 0 is a way patrol p sees (g = -1 - (4p + k)): k = 0 from
  // its end a (where the patrol stands at a), 1 from b, 2 from all of ab, 3 from the foot of the
  // perpendicular on ab (docs/static_cover.md, Patrols).
  static int patrol_guard(int p, int k) { return -1 - (4 * p + k); }
  static int patrol_of(int g) { return (-1 - g) / 4; }
  static int end_of(int g) { return (-1 - g) % 4; }
  bool guard_sees(int g, const Point& x, const PointD& xd) const;
  bool guard_sees_convex(int g, const std::vector<Point>& piece) const;
  bool patrol_covers(int p, const Witness& w) const;
  bool patrol_covers(int p, int w) const {  // its column's list (exact tests, made once per witness)
    return std::binary_search(patrols_[p].covers.begin(), patrols_[p].covers.end(), w);
  }
  // The order a patrol's ways are tried in: from all of ab first (no side of it to keep to).
  static constexpr std::array<int, 4> kPatrolWays{2, 0, 1, 3};
  void cut_for_point(const Point& g, const ConvexPiece& c, std::vector<ConvexPiece>& slices) const;
  int add_patrols(const std::vector<int>& statics);
  void cut_for_patrol(int p, const ConvexPiece& c, std::vector<ConvexPiece>& slices) const;
  std::vector<Point> lower_bound() const;
  void add_chord_candidates();
  bool out_of_time() const {
    return options_.time_limit_seconds > 0 && seconds_since(start_) > options_.time_limit_seconds;
  }
  void say(const std::string& s) const {
    if (progress_) progress_(s);
  }

  const Polygon& polygon_;
  const Triangulation& tri_;
  const StaticCoverOptions& options_;
  const CoverProgress& progress_;
  const std::vector<MobileCellOffer>& offers_;
  std::vector<std::vector<int>> tri_offers_;  // per triangle: the offered mobile cells holding it
  FloorIndex floor_;
  VisibilityOracle oracle_;
  Clock::time_point start_;
  double margin_ = 0;
  double visibility_seconds_ = 0;

  std::vector<Point> cand_;
  std::vector<PointD> cand_d_;
  std::map<Point, int> cand_index_;
  int grid_n_ = 1;
  double gx0_ = 0, gy0_ = 0, gcell_ = 1;
  std::vector<std::vector<int>> grid_;  // candidates by cell

  std::vector<Witness> wit_;
  std::map<Point, int> wit_index_;
  std::vector<std::vector<int>> tri_witnesses_;  // per triangle: witnesses inside it

  // Patrol columns: the segment ab (in the floor), |ab|^2, and the witnesses it covers among the
  // first `checked` (witnesses are only ever added).
  struct PatrolColumn {
    Point a, b;
    PointD ad, bd;
    Rational len2;
    std::vector<int> covers;
    std::size_t checked = 0;
    // (x - a).(b - a): <= 0 where the patrol stands at a, >= len2 at b, the foot between.
    Rational along(const Point& x) const { return (x.x - a.x) * (b.x - a.x) + (x.y - a.y) * (b.y - a.y); }
    Point foot(const Rational& t) const { return {a.x + t / len2 * (b.x - a.x), a.y + t / len2 * (b.y - a.y)}; }
  };
  std::vector<PatrolColumn> patrols_;
  std::set<std::pair<Point, Point>> patrol_segments_;  // segments already formed
};

int CoverSolver::add_candidate(const Point& p) {
  const auto it = cand_index_.find(p);
  if (it != cand_index_.end()) return it->second;
  const int id = static_cast<int>(cand_.size());
  cand_index_.emplace(p, id);
  cand_.push_back(p);
  const PointD pd = to_double(p);
  cand_d_.push_back(pd);
  grid_[static_cast<std::size_t>(cell_of(pd.y, gy0_)) * grid_n_ + cell_of(pd.x, gx0_)].push_back(id);
  for (Witness& w : wit_)
    if (prefilter(w.vis, pd, margin_) >= 0 && floor_.sees(p, pd, w.p, w.d)) w.seers.push_back(id);
  return id;
}

int CoverSolver::add_witness(const Point& p, int triangle) {
  const auto it = wit_index_.find(p);
  if (it != wit_index_.end()) return it->second;
  const auto t0 = Clock::now();
  Witness w;
  w.p = p;
  w.d = to_double(p);
  w.vis = oracle_.visibility(p);
  w.triangle = triangle;
  const int i0 = cell_of(w.vis.x0 - margin_, gx0_), i1 = cell_of(w.vis.x1 + margin_, gx0_);
  const int j0 = cell_of(w.vis.y0 - margin_, gy0_), j1 = cell_of(w.vis.y1 + margin_, gy0_);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      for (int c : grid_[static_cast<std::size_t>(j) * grid_n_ + i])
        if (prefilter(w.vis, cand_d_[c], margin_) >= 0 && floor_.sees(cand_[c], cand_d_[c], w.p, w.d))
          w.seers.push_back(c);
  std::sort(w.seers.begin(), w.seers.end());
  const int id = static_cast<int>(wit_.size());
  wit_index_.emplace(p, id);
  wit_.push_back(std::move(w));
  if (triangle >= 0) tri_witnesses_[triangle].push_back(id);
  visibility_seconds_ += seconds_since(t0);
  return id;
}

bool CoverSolver::guard_sees(int g, const Point& x, const PointD& xd) const {
  if (g >= 0) return floor_.sees(cand_[g], cand_d_[g], x, xd);
  const PatrolColumn& p = patrols_[patrol_of(g)];
  switch (end_of(g)) {
    case 0: return p.along(x) <= 0 && floor_.sees(p.a, p.ad, x, xd);
    case 1: return p.along(x) >= p.len2 && floor_.sees(p.b, p.bd, x, xd);
    case 2: return floor_.sees(p.a, p.ad, x, xd) && floor_.sees(p.b, p.bd, x, xd);
    default: {
      const Rational t = p.along(x);
      if (t < 0 || t > p.len2) return false;
      const Point f = p.foot(t);
      return floor_.sees(f, to_double(f), x, xd);
    }
  }
}

bool CoverSolver::guard_sees_convex(int g, const std::vector<Point>& piece) const {
  if (g >= 0) return floor_.sees_convex(cand_[g], piece);
  const PatrolColumn& p = patrols_[patrol_of(g)];
  return patrol_sees_convex(floor_, p.a, p.b, end_of(g), piece);
}

bool CoverSolver::patrol_covers(int p, const Witness& w) const {
  for (int k = 0; k < 4; ++k)
    if (guard_sees(patrol_guard(p, k), w.p, w.d)) return true;
  return false;
}

void cut_along(std::vector<ConvexPiece>& slices, const Point& a, const Point& b) {
  std::vector<ConvexPiece> next;
  for (const ConvexPiece& s : slices)
    for (ConvexPiece& t : split(s, a, b)) next.push_back(std::move(t));
  slices = std::move(next);
}

void CoverSolver::cut_for_point(const Point& g, const ConvexPiece& c, std::vector<ConvexPiece>& slices) const {
  // The lines of the walls through g, and the lines from g through the floor's vertices in the
  // closed hull of g and c.
  for (int e : floor_.edges_containing(g)) cut_along(slices, floor_.vertices()[e], floor_.vertices()[floor_.next(e)]);
  for (int v : floor_.vertices_inside_hull(g, c.v, true)) cut_along(slices, g, floor_.vertices()[v]);
}

void CoverSolver::cut_for_patrol(int p, const ConvexPiece& c, std::vector<ConvexPiece>& slices) const {
  // Along the perpendiculars to ab at a and b (each slice then lies where the patrol stands at a,
  // at b, or at the foot), the lines of the walls through a and b, the lines from a and from b
  // through the floor's vertices in the closed hull of c and that end, and the perpendiculars
  // through the floor's vertices in the closed hull of c and its projection on ab. Every wall
  // that meets one of these hulls' interiors then ends on a cut or crosses it from side to side,
  // so each slice is seen whole or not at all in each way.
  const PatrolColumn& q = patrols_[p];
  const Point dir(q.b.y - q.a.y, q.a.x - q.b.x);  // perpendicular to ab
  const auto perpendicular = [&](const Point& x) { cut_along(slices, x, Point(x.x + dir.x, x.y + dir.y)); };
  perpendicular(q.a);
  perpendicular(q.b);
  cut_for_point(q.a, c, slices);
  cut_for_point(q.b, c, slices);
  std::vector<Rational> t;
  for (const Point& v : c.v) t.push_back(q.along(v));
  Rational lo = *std::min_element(t.begin(), t.end()), hi = *std::max_element(t.begin(), t.end());
  if (lo < 0) lo = 0;
  if (hi > q.len2) hi = q.len2;
  if (lo <= hi) {
    // The floor's vertices in the closed hull of c and its projection [f, h] on ab.
    const std::vector<Point> with_f = convex_hull_with(q.foot(lo), c.v);
    for (int v : floor_.vertices_inside_hull(q.foot(hi), with_f, true)) perpendicular(floor_.vertices()[v]);
  }
}

bool CoverSolver::prove_piece(const ConvexPiece& c, std::vector<int>& local, const std::vector<int>& chosen_list,
                              int depth, TriangleProof& out) const {
  if (depth > 64 || ++out.tested > options_.max_pieces_per_triangle) {
    out.limit = true;
    return false;
  }
  for (int g : local)
    if (guard_sees_convex(g, c.v)) {
      out.leaves.emplace_back(c.v, g);
      return true;
    }
  const Point x = centroid(c.v);
  const PointD xd = to_double(x);
  int guard = -1;
  bool found = false;
  for (int g : local)
    if (guard_sees(g, x, xd)) {
      guard = g, found = true;
      break;
    }
  if (!found) {
    for (int g : chosen_list)
      if (!std::binary_search(local.begin(), local.end(), g) && guard_sees(g, x, xd)) {
        guard = g, found = true;
        local.insert(std::upper_bound(local.begin(), local.end(), g), g);
        break;
      }
  }
  if (!found) {
    // x is unseen; its rounding is kept as the witness when it is unseen too.
    const Point r = simple_interior_point(c.v);
    const PointD rd = to_double(r);
    bool seen = false;
    for (int g : chosen_list) seen = seen || guard_sees(g, r, rd);
    out.counterexamples.push_back(seen ? x : r);
    return false;
  }
  // The guard sees x but not all of c: cut c along the lines of the walls through the guard and
  // the lines from the guard through the floor's vertices in the closed hull of the guard and c.
  // Every wall that meets the hull's interior then either ends on one of these lines or crosses
  // the hull from side to side, so each slice is seen whole or not at all. (A patrol: every way it
  // sees, cut_for_patrol.)
  std::vector<ConvexPiece> slices{c};
  std::vector<int> ways{guard};
  if (guard >= 0) {
    cut_for_point(cand_[guard], c, slices);
  } else {
    const int p = patrol_of(guard);
    cut_for_patrol(p, c, slices);
    ways.clear();
    for (int k : kPatrolWays) ways.push_back(patrol_guard(p, k));
  }
  if (slices.size() == 1) {
    // No vertex to cut along (a hole's edge seen edge-on): halve the piece instead.
    const Point mid((c.v[0].x + c.v[1].x) / 2, (c.v[0].y + c.v[1].y) / 2);
    slices = split(c, mid, c.v[2 % c.v.size()]);
  }
  // Every slice is tried, so that one round finds each unseen part of the triangle (up to a few).
  bool all = true;
  for (const ConvexPiece& s : slices) {
    bool held = false;
    for (int g : ways)
      if (guard_sees_convex(g, s.v)) {
        out.leaves.emplace_back(s.v, g);
        held = true;
        break;
      }
    if (held) continue;
    if (!prove_piece(s, local, chosen_list, depth + 1, out)) {
      all = false;
      if (out.limit || out.counterexamples.size() >= 16) return false;
    }
  }
  return all;
}

TriangleProof CoverSolver::prove_triangle(int t, const std::vector<char>& chosen, const std::vector<int>& chosen_list,
                                          const std::vector<int>& patrol_list) const {
  TriangleProof out;
  std::vector<int> local;
  for (int w : tri_witnesses_[t])
    for (int g : wit_[w].seers)
      if (chosen[g]) local.push_back(g);
  // Patrols take part in every way they see.
  std::vector<int> all = chosen_list;
  for (int p : patrol_list) {
    for (int k : kPatrolWays) all.push_back(patrol_guard(p, k));
    for (int w : tri_witnesses_[t])
      if (patrol_covers(p, w))
        for (int k : kPatrolWays)
          if (guard_sees(patrol_guard(p, k), wit_[w].p, wit_[w].d)) local.push_back(patrol_guard(p, k));
  }
  std::sort(local.begin(), local.end());
  local.erase(std::unique(local.begin(), local.end()), local.end());
  ConvexPiece c;
  const auto& tr = tri_.triangles[t];
  for (int k = 0; k < 3; ++k) {
    c.v.push_back(floor_.vertices()[tr[k]]);
    c.line.push_back({floor_.vertices()[tr[k]], floor_.vertices()[tr[(k + 1) % 3]]});
  }
  out.proved = prove_piece(c, local, all, 0, out);
  for (const auto& leaf : out.leaves) out.used.push_back(leaf.second);
  std::sort(out.used.begin(), out.used.end());
  out.used.erase(std::unique(out.used.begin(), out.used.end()), out.used.end());
  return out;
}

int CoverSolver::add_patrols(const std::vector<int>& statics) {
  // Segments: between two of the cover's static guards that see each other, the same extended to
  // the walls both ways, and through each static guard the longest horizontal and vertical
  // segments in the floor. The program chooses.
  int added = 0;
  const auto add = [&](const Point& a, const Point& b) {
    if (a == b) return;
    const std::pair<Point, Point> key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
    if (!patrol_segments_.insert(key).second) return;
    if (!floor_.sees(a, b)) return;
    PatrolColumn c;
    c.a = key.first, c.b = key.second;
    c.ad = to_double(c.a), c.bd = to_double(c.b);
    const Rational dx = c.b.x - c.a.x, dy = c.b.y - c.a.y;
    c.len2 = dx * dx + dy * dy;
    patrols_.push_back(std::move(c));
    ++added;
  };
  const auto reach = [&](const Point& from, const Point& toward) -> Point {
    const Point beyond(2 * from.x - toward.x, 2 * from.y - toward.y);  // away from `toward`
    const std::optional<Point> hit = floor_.shoot(from, beyond);
    return hit ? *hit : from;
  };
  for (int g : statics) {
    const Point& p = cand_[g];
    for (const Point& d : {Point(1, 0), Point(0, 1)}) {
      const Point fwd(p.x + d.x, p.y + d.y), back(p.x - d.x, p.y - d.y);
      add(reach(p, back), reach(p, fwd));
    }
  }
  for (std::size_t i = 0; i < statics.size(); ++i)
    for (std::size_t j = i + 1; j < statics.size(); ++j) {
      const Point &a = cand_[statics[i]], &b = cand_[statics[j]];
      if (!floor_.sees(a, cand_d_[statics[i]], b, cand_d_[statics[j]])) continue;
      add(a, b);
      add(reach(a, b), reach(b, a));
    }
  return added;
}

std::vector<Point> CoverSolver::lower_bound() const {
  // Greedy: witnesses seen by the fewest candidates first; keep one when its visibility polygon
  // meets none kept. Only polygons checked to contain the true one take part (each edge runs
  // along a wall or along a ray from the witness, turning counter-clockwise round it).
  std::vector<int> order(wit_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return wit_[a].seers.size() < wit_[b].seers.size();
  });
  const auto contains_true_polygon = [&](const Witness& w) {
    const auto& r = w.vis.ring;
    const std::size_t m = r.size();
    for (std::size_t i = 0; i < m; ++i) {
      const Point &a = r[i], &b = r[(i + 1) % m];
      const int o = orientation(w.p, a, b);
      if (o < 0) return false;
      if (o == 0) continue;  // along a ray from the witness
      // Along a wall: a wall edge holds both ends.
      bool wall = false;
      for (int v = 0; v < floor_.size() && !wall; ++v) {
        const Point &p = floor_.vertices()[v], &q = floor_.vertices()[floor_.next(v)];
        const PointD &pd = floor_.vertices_d()[v], &qd = floor_.vertices_d()[floor_.next(v)];
        const PointD ad = w.vis.ring_d[i], bd = w.vis.ring_d[(i + 1) % m];
        if (std::max(ad.x, bd.x) < std::min(pd.x, qd.x) - margin_ || std::min(ad.x, bd.x) > std::max(pd.x, qd.x) + margin_ ||
            std::max(ad.y, bd.y) < std::min(pd.y, qd.y) - margin_ || std::min(ad.y, bd.y) > std::max(pd.y, qd.y) + margin_)
          continue;
        wall = on_segment(p, q, a) && on_segment(p, q, b);
      }
      if (!wall) return false;
    }
    return true;
  };
  std::vector<int> kept;
  for (int w : order) {
    if (out_of_time()) break;
    const Witness& a = wit_[w];
    bool ok = true;
    for (int k : kept) {
      const Witness& b = wit_[k];
      if (a.vis.x1 < b.vis.x0 || b.vis.x1 < a.vis.x0 || a.vis.y1 < b.vis.y0 || b.vis.y1 < a.vis.y0) continue;
      if (!rings_disjoint(a.vis.ring, a.vis.ring_d, b.vis.ring, b.vis.ring_d)) {
        ok = false;
        break;
      }
    }
    if (ok && contains_true_polygon(a)) kept.push_back(w);
  }
  std::vector<Point> out;
  for (int k : kept) out.push_back(wit_[k].p);
  return out;
}

void CoverSolver::add_chord_candidates() {
  // The extensions of the two walls at each reflex vertex, up to the first wall they meet: a
  // guard sees round the corner on both sides exactly in the wedge they bound. Their ends and
  // their crossings are candidates (in orthogonal plans, the grid that optimal guards stand on).
  struct Chord {
    Point a, b;
    PointD ad, bd;
  };
  std::vector<Chord> chords;
  for (int v = 0; v < floor_.size(); ++v) {
    if (!floor_.reflex(v)) continue;
    const Point& p = floor_.vertices()[v];
    for (int u : {floor_.prev(v), floor_.next(v)}) {
      const Point& q = floor_.vertices()[u];
      const Point beyond(2 * p.x - q.x, 2 * p.y - q.y);  // on the extension of wall q-p
      if (auto hit = floor_.shoot(p, beyond)) {
        chords.push_back({p, *hit, to_double(p), to_double(*hit)});
        add_candidate(*hit);
      }
    }
  }
  for (std::size_t i = 0; i < chords.size(); ++i) {
    const Chord& c = chords[i];
    for (std::size_t j = i + 1; j < chords.size(); ++j) {
      const Chord& d = chords[j];
      if (std::max(c.ad.x, c.bd.x) < std::min(d.ad.x, d.bd.x) || std::min(c.ad.x, c.bd.x) > std::max(d.ad.x, d.bd.x) ||
          std::max(c.ad.y, c.bd.y) < std::min(d.ad.y, d.bd.y) || std::min(c.ad.y, c.bd.y) > std::max(d.ad.y, d.bd.y))
        continue;
      const int o1 = orientation(c.a, c.b, d.a), o2 = orientation(c.a, c.b, d.b);
      const int o3 = orientation(d.a, d.b, c.a), o4 = orientation(d.a, d.b, c.b);
      if (o1 * o2 >= 0 || o3 * o4 >= 0) continue;  // proper crossings only
      add_candidate(intersect_lines({c.a, c.b}, {d.a, d.b}));
    }
  }
}

StaticCover CoverSolver::run() {
  StaticCover cover;
  const int nt = static_cast<int>(tri_.triangles.size());
  tri_witnesses_.assign(nt, {});
  const bool patrols_allowed = options_.patrol_speed_cap >= 1 && floor_.rings() == 1;
  int patrol_passes = 0;
  for (int v = 0; v < floor_.size(); ++v) add_candidate(floor_.vertices()[v]);
  if (options_.chord_candidates) add_chord_candidates();
  // First witnesses: each triangle's centre, and a point near each convex corner.
  std::vector<int> corner_triangle(floor_.size(), -1);
  for (int t = 0; t < nt; ++t)
    for (int v : tri_.triangles[t])
      if (corner_triangle[v] < 0) corner_triangle[v] = t;
  say("static cover: " + std::to_string(nt) + " triangles, " + std::to_string(floor_.size()) + " vertices");
  for (int t = 0; t < nt; ++t) {
    std::vector<Point> tr;
    for (int v : tri_.triangles[t]) tr.push_back(floor_.vertices()[v]);
    add_witness(simple_interior_point(tr), t);
  }
  for (int v = 0; v < floor_.size(); ++v) {
    if (floor_.reflex(v) || corner_triangle[v] < 0) continue;
    const int t = corner_triangle[v];
    std::vector<Point> tr;
    for (int u : tri_.triangles[t]) tr.push_back(floor_.vertices()[u]);
    const Point c = centroid(tr), &p = floor_.vertices()[v];
    // An eighth of the way from the corner to the centre, rounded where it stays inside.
    Point q(p.x + (c.x - p.x) / 8, p.y + (c.y - p.y) / 8);
    const PointD qd = nearest_double(q);
    if (std::isfinite(qd.x) && std::isfinite(qd.y)) {
      Point r{Rational(qd.x), Rational(qd.y)};
      if (strictly_inside(tr, r)) q = std::move(r);
    }
    add_witness(q, t);
  }
  // Offered mobile cells may overlap; the program chooses pairwise disjoint ones (at most one of
  // the offers holding a triangle).
  tri_offers_.assign(nt, {});
  for (std::size_t m = 0; m < offers_.size(); ++m)
    for (int t : offers_[m].triangles) {
      if (t < 0 || t >= nt || (!tri_offers_[t].empty() && tri_offers_[t].back() == static_cast<int>(m)))
        throw Error("internal error: a mobile cell offered with a triangle not of the floor, or twice");
      tri_offers_[t].push_back(static_cast<int>(m));
    }
  const int offers = static_cast<int>(offers_.size());
  std::vector<std::vector<int>> overlapping;  // offer groups, each holding a triangle (offer ids)
  for (const auto& held : tri_offers_)
    if (held.size() > 1) overlapping.push_back(held);
  std::sort(overlapping.begin(), overlapping.end());
  overlapping.erase(std::unique(overlapping.begin(), overlapping.end()), overlapping.end());
  std::vector<int> solution;               // static candidates
  std::vector<char> mobile_on(offers, 0);  // offered mobile cells chosen
  std::vector<char> patrol_on;             // patrol columns chosen
  std::vector<int> patrol_list;            // ... as a list
  const auto in_mobile = [&](int t) {
    return t >= 0 && std::any_of(tri_offers_[t].begin(), tri_offers_[t].end(), [&](int m) { return mobile_on[m] != 0; });
  };
  std::vector<TriangleProof> proofs(nt);
  std::vector<char> proof_valid(nt, 0);
  double ilp_seconds = 0, proof_seconds = 0;
  for (cover.iterations = 1;; ++cover.iterations) {
    check_stop();
    if (out_of_time()) {
      cover.reason = "time limit";
      break;
    }
    if (cover.iterations > options_.max_iterations) {
      cover.reason = "round limit";
      break;
    }
    // Witnesses no candidate sees become candidates themselves.
    for (std::size_t w = 0; w < wit_.size(); ++w)
      if (wit_[w].seers.empty()) add_candidate(wit_[w].p);
    // Columns: the static candidates, then the offered mobile cells (each covers its witnesses),
    // then the patrols.
    const int columns = static_cast<int>(cand_.size());
    const int npatrols = static_cast<int>(patrols_.size());
    patrol_on.resize(npatrols, 0);
    std::vector<std::vector<int>> rows;
    rows.reserve(wit_.size());
    for (const Witness& w : wit_) {
      rows.push_back(w.seers);
      if (w.triangle >= 0)
        for (int m : tri_offers_[w.triangle]) rows.back().push_back(columns + m);
    }
    // A patrol's witnesses: checked once each (witnesses are only added), in parallel.
    parallel_for(npatrols, std::max(1, options_.threads), [&](int p, int) {
      PatrolColumn& c = patrols_[p];
      const double x0 = std::min(c.ad.x, c.bd.x), x1 = std::max(c.ad.x, c.bd.x);
      const double y0 = std::min(c.ad.y, c.bd.y), y1 = std::max(c.ad.y, c.bd.y);
      for (; c.checked < wit_.size(); ++c.checked) {
        const Witness& w = wit_[c.checked];
        // It sees a point of ab: its visibility polygon's box meets the segment's.
        if (w.vis.x1 < x0 - margin_ || w.vis.x0 > x1 + margin_ || w.vis.y1 < y0 - margin_ || w.vis.y0 > y1 + margin_) continue;
        if (patrol_covers(p, w)) c.covers.push_back(static_cast<int>(c.checked));
      }
    });
    for (int p = 0; p < npatrols; ++p)
      for (int w : patrols_[p].covers) rows[w].push_back(columns + offers + p);
    // Start from the last round's cover, completed greedily for the new witnesses.
    std::vector<char> in(columns + offers + npatrols, 0);
    for (int g : solution) in[g] = 1;
    for (int m = 0; m < offers; ++m) in[columns + m] = mobile_on[m];
    for (int p = 0; p < npatrols; ++p) in[columns + offers + p] = patrol_on[p];
    for (const auto& r : rows)
      if (std::none_of(r.begin(), r.end(), [&](int c) { return in[c] != 0; })) in[r.front()] = 1;
    std::vector<int> start;
    for (std::size_t c = 0; c < in.size(); ++c)
      if (in[c]) start.push_back(static_cast<int>(c));
    auto t0 = Clock::now();
    double budget = options_.ilp_seconds;
    if (options_.time_limit_seconds > 0)
      budget = std::min(budget, std::max(0.5, options_.time_limit_seconds - seconds_since(start_)));
    if (const StopToken* stop = current_stop(); stop && stop->has_deadline())
      budget = std::min(budget, std::max(0.05, stop->seconds_left()));
    // A mobile cell costs a little more than a static guard: on a tie the static plan (speed 0)
    // wins, and never a guard more for it (the offers' extra costs add up to less than one).
    // A patrol likewise (its extra costs add up to less than a quarter).
    std::vector<double> costs(columns, 1.0);
    costs.resize(columns + offers, 1.0 + 0.5 / std::max(1, offers));
    costs.resize(columns + offers + npatrols, 1.0 + 0.25 / std::max(1, npatrols));
    std::vector<std::vector<int>> packing = overlapping;
    for (auto& g : packing)
      for (int& m : g) m += columns;
    const SetCoverResult ilp = solve_set_cover(columns + offers + npatrols, rows, start, budget, costs, packing);
    ilp_seconds += seconds_since(t0);
    solution.clear();
    patrol_list.clear();
    std::fill(mobile_on.begin(), mobile_on.end(), 0);
    std::fill(patrol_on.begin(), patrol_on.end(), 0);
    for (int c : ilp.chosen) {
      if (c < columns) solution.push_back(c);
      else if (c < columns + offers) mobile_on[c - columns] = 1;
      else patrol_on[c - columns - offers] = 1, patrol_list.push_back(c - columns - offers);
    }
    cover.discretisation_optimal = ilp.optimal;
    std::vector<char> chosen(cand_.size(), 0);
    for (int g : solution) chosen[g] = 1;
    // Prove triangle by triangle; a triangle's earlier proof stands while its guards remain.
    t0 = Clock::now();
    std::vector<int> todo;
    for (int t = 0; t < nt; ++t) {
      if (in_mobile(t)) continue;  // a chosen mobile cell's own proof holds there
      bool valid = proof_valid[t] && proofs[t].proved;
      for (int g : proofs[t].used) valid = valid && (g >= 0 ? chosen[g] != 0 : patrol_on[patrol_of(g)] != 0);
      if (!valid) todo.push_back(t);
    }
    parallel_for(static_cast<int>(todo.size()), std::max(1, options_.threads), [&](int k, int) {
      proofs[todo[k]] = prove_triangle(todo[k], chosen, solution, patrol_list);
    });
    for (int t : todo) proof_valid[t] = 1;
    proof_seconds += seconds_since(t0);
    int failed = 0, limited = 0;
    std::vector<std::pair<Point, int>> found;
    for (int t = 0; t < nt; ++t) {
      if (in_mobile(t) || proofs[t].proved) continue;
      ++failed;
      for (const Point& p : proofs[t].counterexamples) found.emplace_back(p, t);
      if (proofs[t].counterexamples.empty()) ++limited;
    }
    const int mobile_count = static_cast<int>(std::count(mobile_on.begin(), mobile_on.end(), 1));
    say("static cover: round " + std::to_string(cover.iterations) + ": " + std::to_string(solution.size()) +
        " guards" + (offers ? " + " + std::to_string(mobile_count) + " mobile cells" : std::string()) +
        (npatrols ? " + " + std::to_string(patrol_list.size()) + " patrols of " + std::to_string(npatrols) : std::string()) + (ilp.optimal ? "" : " (not proved optimal)") + ", " + std::to_string(wit_.size()) + " witnesses, " +
        std::to_string(cand_.size()) + " candidates, " + std::to_string(failed) + " triangles not yet seen");
    if (failed == 0) {
      // Proved. Patrols through its static guards may replace two or more of them with one.
      if (patrols_allowed && patrol_passes < options_.patrol_passes && !out_of_time()) {
        ++patrol_passes;
        const int added = add_patrols(solution);
        say("static cover: " + std::to_string(added) + " patrols formed through its " + std::to_string(solution.size()) +
            " static guards");
        if (added > 0) continue;
      }
      cover.verdict = CoverVerdict::kProved;
      break;
    }
    if (found.empty()) {
      cover.reason = "proof limit";
      break;
    }
    // Each unseen point becomes a witness. (Its visibility polygon's corners as candidates, as some
    // solvers do, sit exactly where sight ends: covers then leave ever thinner slivers unseen and
    // the rounds do not end. The chord crossings see round corners with room to spare.)
    for (const auto& [p, t] : found) {
      add_witness(p, t);
      proof_valid[t] = 0;
    }
  }
  cover.witnesses = static_cast<int>(wit_.size());
  cover.candidates = static_cast<int>(cand_.size());
  cover.ilp_seconds = ilp_seconds;
  cover.proof_seconds = proof_seconds;
  cover.visibility_seconds = visibility_seconds_;
  if (cover.verdict != CoverVerdict::kProved) {
    cover.seconds = seconds_since(start_);
    return cover;
  }
  // Irredundant: each guard needs a witness no other guard sees. A guard without one is dropped
  // when the proof holds without it. Units: static guards (their candidate) and patrols (-1 - p).
  std::vector<char> chosen(cand_.size(), 0);
  for (int g : solution) chosen[g] = 1;
  const auto unit_active = [&](int u) { return u >= 0 ? chosen[u] != 0 : patrol_on[-1 - u] != 0; };
  const auto unit_covers = [&](int u, int wi, bool exact) {
    const Witness& w = wit_[wi];
    if (u < 0) return exact ? patrol_covers(-1 - u, w) : patrol_covers(-1 - u, wi);
    return exact ? floor_.sees(cand_[u], cand_d_[u], w.p, w.d) : std::binary_search(w.seers.begin(), w.seers.end(), u);
  };
  const auto unit_used = [&](int u, const TriangleProof& pr) {
    if (u >= 0) return std::binary_search(pr.used.begin(), pr.used.end(), u);
    return std::any_of(pr.used.begin(), pr.used.end(), [&](int g) { return g < 0 && patrol_of(g) == -1 - u; });
  };
  std::vector<int> units = solution;
  for (int p : patrol_list) units.push_back(-1 - p);
  const auto active_lists = [&](std::vector<int>& statics, std::vector<int>& pats) {
    statics.clear(), pats.clear();
    for (int u : units)
      if (unit_active(u)) (u >= 0 ? statics : pats).push_back(u >= 0 ? u : -1 - u);
  };
  std::map<int, Point> private_of;
  for (int g : units) {
    std::optional<Point> mine;
    for (int wi = 0; wi < static_cast<int>(wit_.size()); ++wi) {
      const Witness& w = wit_[wi];
      if (in_mobile(w.triangle) || !unit_covers(g, wi, false)) continue;
      bool alone = true;
      for (int h : units)
        if (h != g && unit_active(h) && unit_covers(h, wi, true)) {
          alone = false;
          break;
        }
      if (alone) {
        mine = w.p;
        break;
      }
    }
    if (mine) {
      private_of.emplace(g, *mine);
      continue;
    }
    // Try without g: re-prove the triangles that used it.
    (g >= 0 ? chosen[g] : patrol_on[-1 - g]) = 0;
    std::vector<int> rest, rest_patrols;
    active_lists(rest, rest_patrols);
    bool holds = true;
    std::vector<std::pair<int, TriangleProof>> redone;
    for (int t = 0; t < nt && holds; ++t) {
      if (in_mobile(t) || !unit_used(g, proofs[t])) continue;
      TriangleProof p = prove_triangle(t, chosen, rest, rest_patrols);
      if (!p.proved) {
        holds = false;
        if (!p.counterexamples.empty()) mine = p.counterexamples.front();
      }
      redone.emplace_back(t, std::move(p));
    }
    if (holds) {
      for (auto& [t, p] : redone) proofs[t] = std::move(p);
      continue;  // g dropped
    }
    (g >= 0 ? chosen[g] : patrol_on[-1 - g]) = 1;
    if (!mine) throw Error("internal error: a guard of the static cover with no private witness");
    private_of.emplace(g, *mine);
  }
  // A chosen mobile cell is dropped when the other guards prove its triangles without it.
  std::vector<int> kept_static, kept_patrols;
  active_lists(kept_static, kept_patrols);
  for (int m = 0; m < offers; ++m) {
    if (!mobile_on[m]) continue;
    std::vector<std::pair<int, TriangleProof>> redone;
    bool holds = true;
    for (int t : offers_[m].triangles) {
      TriangleProof p = prove_triangle(t, chosen, kept_static, kept_patrols);
      holds = holds && p.proved;
      if (!holds) break;
      redone.emplace_back(t, std::move(p));
    }
    if (!holds) continue;
    mobile_on[m] = 0;
    for (auto& [t, p] : redone) proofs[t] = std::move(p);
  }
  for (int m = 0; m < offers; ++m)
    if (mobile_on[m]) {
      cover.mobile_cells.push_back(m);
      cover.mobile_cell_triangles.push_back(offers_[m].triangles);
    }
  std::map<int, int> guard_of;
  for (int g : kept_static) {
    guard_of[g] = static_cast<int>(cover.guards.size());
    cover.guards.push_back(cand_[g]);
    cover.private_witness.push_back(private_of.at(g));
  }
  // Patrols: the projection on a segment moves no faster than the point projected, so a patrol
  // needs the intruder's speed (ratio 1). One whose pieces are all seen from one end stands there:
  // a static guard.
  std::map<int, std::pair<int, int>> patrol_as;  // patrol -> (static guard, -1) or (-1, patrol index)
  for (int p : kept_patrols) {
    int ways = 0;  // bit k: a piece held from its end k (0: a, 1: b), 4 from every point, 8 from the foot
    for (int t = 0; t < nt; ++t)
      if (!in_mobile(t))
        for (const auto& [piece, g] : proofs[t].leaves)
          if (g < 0 && patrol_of(g) == p) ways |= 1 << end_of(g);
    const PatrolColumn& c = patrols_[p];
    if ((ways & ~5) == 0 || (ways & ~6) == 0) {
      patrol_as[p] = {static_cast<int>(cover.guards.size()), -1};
      cover.guards.push_back((ways & ~5) == 0 ? c.a : c.b);
      cover.private_witness.push_back(private_of.at(-1 - p));
      continue;
    }
    patrol_as[p] = {-1, static_cast<int>(cover.patrols.size())};
    cover.patrols.push_back({c.a, c.b, 1.0, private_of.at(-1 - p)});
  }
  for (int t = 0; t < nt; ++t)
    if (!in_mobile(t))
      for (const auto& [piece, g] : proofs[t].leaves) {
        if (g >= 0) {
          cover.pieces.push_back({piece, guard_of.at(g), t});
          continue;
        }
        const auto [as_static, as_patrol] = patrol_as.at(patrol_of(g));
        if (as_static >= 0) cover.pieces.push_back({piece, as_static, t});
        else cover.pieces.push_back({piece, -1, t, as_patrol, end_of(g)});
      }
  cover.triangles = tri_.triangles;
  say("static cover: lower bound");
  cover.lower_bound_witnesses = lower_bound();
  cover.seconds = seconds_since(start_);
  return cover;
}

}  // namespace

StaticCover solve_static_cover(const Polygon& polygon, const Triangulation& triangulation,
                               const StaticCoverOptions& options, const CoverProgress& progress,
                               const std::vector<MobileCellOffer>& mobile) {
  CoverSolver solver(polygon, triangulation, options, progress, mobile);
  return solver.run();
}

std::string check_cover_proof(const Polygon& polygon, const Triangulation& triangulation, const StaticCover& cover) {
  const FloorIndex floor(polygon);
  if (!cover.patrols.empty() && floor.rings() != 1) return "patrols in a floor with holes";
  for (std::size_t k = 0; k < cover.patrols.size(); ++k) {
    const Patrol& q = cover.patrols[k];
    if (q.a == q.b || !floor.sees(q.a, q.b)) return "patrol " + std::to_string(k) + ": its segment leaves the floor";
    if (!(q.speed_ratio >= 1)) return "patrol " + std::to_string(k) + ": a speed bound below the intruder's";
  }
  std::vector<std::vector<int>> by_triangle(triangulation.triangles.size());
  for (std::size_t i = 0; i < cover.pieces.size(); ++i) {
    const CoverPiece& p = cover.pieces[i];
    if (p.triangle < 0 || p.triangle >= static_cast<int>(by_triangle.size())) return "piece " + std::to_string(i) + ": no such triangle";
    if (p.patrol < 0 && (p.guard < 0 || p.guard >= static_cast<int>(cover.guards.size())))
      return "piece " + std::to_string(i) + ": no such guard";
    by_triangle[p.triangle].push_back(static_cast<int>(i));
  }
  std::vector<char> mobile(by_triangle.size(), 0);
  for (const auto& cell : cover.mobile_cell_triangles)
    for (int t : cell) {
      if (t < 0 || t >= static_cast<int>(mobile.size()) || mobile[t]) return "mobile cells overlap or leave the floor";
      mobile[t] = 1;
    }
  for (std::size_t t = 0; t < by_triangle.size(); ++t) {
    if (mobile[t]) {
      if (!by_triangle[t].empty()) return "triangle " + std::to_string(t) + ": in a mobile cell and in pieces";
      continue;  // the mobile cell's own proof holds there
    }
    std::vector<Point> tr;
    for (int v : triangulation.triangles[t]) tr.push_back(floor.vertices()[v]);
    Rational area = 0;
    for (int i : by_triangle[t]) {
      const CoverPiece& p = cover.pieces[i];
      const std::size_t m = p.polygon.size();
      if (m < 3) return "piece " + std::to_string(i) + ": fewer than 3 corners";
      for (std::size_t k = 0; k < m; ++k)
        if (orientation(p.polygon[k], p.polygon[(k + 1) % m], p.polygon[(k + 2) % m]) <= 0)
          return "piece " + std::to_string(i) + ": not strictly convex and counter-clockwise";
      for (const Point& q : p.polygon)
        for (int k = 0; k < 3; ++k)
          if (orientation(tr[k], tr[(k + 1) % 3], q) < 0) return "piece " + std::to_string(i) + ": outside its triangle";
      if (p.patrol >= 0) {
        if (p.patrol >= static_cast<int>(cover.patrols.size())) return "piece " + std::to_string(i) + ": no such patrol";
        const Patrol& q = cover.patrols[p.patrol];
        if (!patrol_sees_convex(floor, q.a, q.b, p.end, p.polygon))
          return "piece " + std::to_string(i) + ": its patrol does not see it whole from where it stands";
      } else if (!floor.sees_convex(cover.guards[p.guard], p.polygon)) {
        return "piece " + std::to_string(i) + ": its guard does not see it whole";
      }
      area += twice_signed_area(p.polygon);
    }
    // Pairwise disjoint interiors (a separating edge line), and the areas add up.
    const auto& ids = by_triangle[t];
    for (std::size_t a = 0; a < ids.size(); ++a)
      for (std::size_t b = a + 1; b < ids.size(); ++b) {
        const auto &P = cover.pieces[ids[a]].polygon, &Q = cover.pieces[ids[b]].polygon;
        const auto separates = [](const std::vector<Point>& A, const std::vector<Point>& B) {
          for (std::size_t k = 0; k < A.size(); ++k) {
            bool all = true;
            for (const Point& q : B)
              if (orientation(A[k], A[(k + 1) % A.size()], q) > 0) {
                all = false;
                break;
              }
            if (all) return true;
          }
          return false;
        };
        if (!separates(P, Q) && !separates(Q, P))
          return "pieces " + std::to_string(ids[a]) + " and " + std::to_string(ids[b]) + " overlap";
      }
    if (area != twice_signed_area(tr)) return "triangle " + std::to_string(t) + ": its pieces do not fill it";
  }
  return "";
}

}  // namespace guardspeed::cover
