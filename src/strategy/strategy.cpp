#include "strategy/strategy.h"


#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>

#include "error.h"
#include "geometry/dyadic.h"
#include "geometry/exact_geometry.h"
#include "plan_types.h"

namespace guardspeed {

namespace {

Rational cross(const Rational& ax, const Rational& ay, const Rational& bx, const Rational& by) {
  return ax * by - ay * bx;
}

/// Parameters t > 0 where the ray c + t u meets the closed segment [a, b].
void ray_hits(const Point& c, const Rational& ux, const Rational& uy, const Point& a, const Point& b,
              std::vector<Rational>& out) {
  const Rational ex = b.x - a.x, ey = b.y - a.y;
  const Rational den = cross(ux, uy, ex, ey);
  const Rational wx = a.x - c.x, wy = a.y - c.y;
  if (den == 0) {
    if (cross(wx, wy, ux, uy) != 0) return;  // parallel, not collinear
    const Rational uu = ux * ux + uy * uy;
    for (const Point* p : {&a, &b}) {
      Rational t = ((p->x - c.x) * ux + (p->y - c.y) * uy) / uu;
      if (t > 0) out.push_back(t);
    }
    return;
  }
  const Rational t = cross(wx, wy, ex, ey) / den;
  const Rational s = cross(wx, wy, ux, uy) / den;
  if (t > 0 && s >= 0 && s <= 1) out.push_back(t);
}

/// Drops consecutive duplicates (cyclically).
std::vector<Point> dedupe(std::vector<Point> ring) {
  std::vector<Point> out;
  for (const Point& p : ring)
    if (out.empty() || out.back() != p) out.push_back(p);
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

Shadow make_shadow(const FilteredRing& filtered, int c, const Point& hub) {
  const std::vector<Point>& ring = filtered.points();
  const std::vector<PointD>& rd = filtered.points_d();
  Shadow s;
  s.corner = ring[c];
  s.end = ring[c];
  const Point& C = ring[c];
  const Rational ux = C.x - hub.x, uy = C.y - hub.y;
  if (ux == 0 && uy == 0) return s;
  const int m = static_cast<int>(ring.size());
  const PointD hd = to_double(hub);
  // The side of each vertex against the ray's line (hub, C): an edge with both ends strictly on
  // one side cannot meet the ray.
  std::vector<int> side(m);
  for (int i = 0; i < m; ++i) side[i] = orientation(hub, hd, C, rd[c], ring[i], rd[i]);
  // And each vertex strictly behind C, on the hub's side of C (the filter decides it, else the
  // vertex counts as not behind): an edge with both ends behind meets the line only there, at
  // t < 0, where no hit counts.
  std::vector<char> behind(m);
  for (int i = 0; i < m; ++i) behind[i] = dot_sign_filter(rd[c], hd, rd[i]) == 1;
  std::vector<Rational> ts;
  for (int i = 0; i < m; ++i) {
    const int j = (i + 1) % m;
    if (side[i] * side[j] <= 0 && !(behind[i] && behind[j])) ray_hits(C, ux, uy, ring[i], ring[j], ts);
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  // The open pieces of the ray between consecutive hits lie wholly inside, outside or along an
  // edge; the ray leaves the cell at the first hit after which its midpoint test fails.
  // Past the last hit the ray is outside, so it leaves at `prev` whether or not the loop breaks.
  Rational prev = 0;
  for (const Rational& t : ts) {
    const Rational mid = (prev + t) / 2;
    if (filtered.locate(Point{C.x + mid * ux, C.y + mid * uy}) < 0) break;
    prev = t;
  }
  if (prev == 0) return s;
  s.end = Point{C.x + prev * ux, C.y + prev * uy};
  // The edge holding the end (the edge into it, when the end is a vertex).
  int e = -1;
  const PointD ed = to_double(s.end);
  for (int i = 0; i < m && e < 0; ++i) {
    const int j = (i + 1) % m;
    const Point &a = ring[i], &b = ring[j];
    if (i == c || j == c || side[i] * side[j] > 0) continue;  // the end lies on the ray's line
    if (on_segment(a, rd[i], b, rd[j], s.end, ed) && s.end != a) e = i;
  }
  if (e < 0) return s;
  std::vector<Point> forward{C}, backward{C, s.end};
  for (int i = (c + 1) % m;; i = (i + 1) % m) {
    forward.push_back(ring[i]);
    if (i == e) break;
  }
  forward.push_back(s.end);
  for (int i = (e + 1) % m; i != c; i = (i + 1) % m) backward.push_back(ring[i]);
  forward = dedupe(std::move(forward));
  backward = dedupe(std::move(backward));
  const auto locate_hub = [&](const std::vector<Point>& side_ring) {  // with the doubles' filters
    if (side_ring.size() < 3) return -1;
    std::vector<PointD> d;
    d.reserve(side_ring.size());
    for (const Point& p : side_ring) d.push_back(to_double(p));
    return locate_in_polygon(side_ring, d, hub, hd);
  };
  const int in_forward = locate_hub(forward);
  const int in_backward = locate_hub(backward);
  if (in_forward < 0 && in_backward >= 0 && forward.size() >= 3) s.pocket = std::move(forward);
  else if (in_backward < 0 && in_forward >= 0 && backward.size() >= 3) s.pocket = std::move(backward);
  return s;
}

}  // namespace

CellStrategy::CellStrategy(GuardCell cell) : cell_(std::move(cell)), ring_(cell_.ring) {
  if (cell_.kind != GuardKind::kMobile) return;
  for (const Spoke& spoke : cell_.roadmap.spokes) {
    const int c = static_cast<int>(std::find(cell_.vertices.begin(), cell_.vertices.end(), spoke.corner) -
                                   cell_.vertices.begin());
    shadows_.push_back(make_shadow(ring_, c, cell_.roadmap.hub));
    pockets_.emplace_back(shadows_.back().pocket);
    rays_.emplace_back(to_double(shadows_.back().corner), to_double(shadows_.back().end));
    std::vector<double> cum{0};
    std::vector<Point> legs{Point{}};
    for (std::size_t k = 1; k < spoke.path.points.size(); ++k) {
      const PointD a = to_double(spoke.path.points[k - 1]), b = to_double(spoke.path.points[k]);
      cum.push_back(cum.back() + std::hypot(b.x - a.x, b.y - a.y));
      legs.push_back({spoke.path.points[k].x - spoke.path.points[k - 1].x,
                      spoke.path.points[k].y - spoke.path.points[k - 1].y});
    }
    lengths_.push_back(std::move(cum));
    legs_.push_back(std::move(legs));
  }
}

void CellStrategy::set_radii(const std::vector<double>& radii, double speed_ratio) {
  cell_.radii = radii;
  cell_.speed_ratio = speed_ratio;
}

RoadmapPosition CellStrategy::position_of(const Point& x, const PointD& xd) const {
  if (cell_.kind != GuardKind::kMobile) return {};
  for (std::size_t j = 0; j < shadows_.size(); ++j)
    if (!pockets_[j].empty() && pockets_[j].locate(x, xd) >= 0)
      return {static_cast<int>(j), spoke_length(static_cast<int>(j))};
  int best = -1;
  double best_ratio = 1;
  for (std::size_t j = 0; j < shadows_.size(); ++j) {
    const double r = cell_.radii[j];
    if (!(r > 0)) continue;
    const double delta = distance_to_segment(rays_[j].first, rays_[j].second, xd);
    if (delta <= r && (best < 0 || delta / r < best_ratio)) {
      best = static_cast<int>(j);
      best_ratio = delta / r;
    }
  }
  if (best < 0) return {};
  return {best, spoke_length(best) * (1 - best_ratio)};
}

Point CellStrategy::point_at(const RoadmapPosition& p) const {
  Point out;
  point_at(p, out);
  return out;
}

void CellStrategy::point_at(const RoadmapPosition& p, Point& out) const {
  if (cell_.kind != GuardKind::kMobile) {
    out = cell_.position;
    return;
  }
  if (p.spoke < 0 || p.along <= 0) {
    out = cell_.roadmap.hub;
    return;
  }
  const std::vector<Point>& pts = cell_.roadmap.spokes[p.spoke].path.points;
  const std::vector<double>& cum = lengths_[p.spoke];
  if (p.along >= cum.back()) {
    out = pts.back();
    return;
  }
  std::size_t k = 1;
  while (k + 1 < cum.size() && cum[k] < p.along) ++k;
  const double len = cum[k] - cum[k - 1];
  const double f = len > 0 ? std::clamp((p.along - cum[k - 1]) / len, 0.0, 1.0) : 0.0;
  if (f == 0 || f == 1) {
    out = pts[f == 0 ? k - 1 : k];
    return;
  }
  thread_local Rational q;
  q = f;
  const Point &a = pts[k - 1], &d = legs_[p.spoke][k];  // d = pts[k] - a
  mpq_mul(out.x.get_mpq_t(), q.get_mpq_t(), d.x.get_mpq_t());
  mpq_add(out.x.get_mpq_t(), out.x.get_mpq_t(), a.x.get_mpq_t());
  mpq_mul(out.y.get_mpq_t(), q.get_mpq_t(), d.y.get_mpq_t());
  mpq_add(out.y.get_mpq_t(), out.y.get_mpq_t(), a.y.get_mpq_t());
}

PointD CellStrategy::point_at_d(const RoadmapPosition& p) const { return to_double(point_at(p)); }

double CellStrategy::roadmap_distance(const RoadmapPosition& a, const RoadmapPosition& b) const {
  const double la = a.spoke < 0 ? 0 : a.along, lb = b.spoke < 0 ? 0 : b.along;
  if (a.spoke == b.spoke || la == 0 || lb == 0) return std::abs(la - lb);
  return la + lb;
}

RoadmapPosition CellStrategy::advance(const RoadmapPosition& from, const RoadmapPosition& to, double step) const {
  if (roadmap_distance(from, to) <= step) return to;
  const double lf = from.spoke < 0 ? 0 : from.along, lt = to.spoke < 0 ? 0 : to.along;
  if (from.spoke == to.spoke || lf == 0 || lt == 0) {
    const int spoke = lf == 0 ? to.spoke : from.spoke;
    return {spoke, lf + (lt > lf ? step : -step)};
  }
  if (lf >= step) return {from.spoke, lf - step};
  return {to.spoke, step - lf};
}

bool CellStrategy::stretch_check_passed(std::uint64_t key, int leg, double u0, double u1) const {
  const std::lock_guard<std::mutex> lock(cover_->mutex);
  const auto found = cover_->stretches.find({key, leg});
  if (found == cover_->stretches.end()) return false;
  const std::vector<std::pair<double, double>>& v = found->second;
  // The last interval starting at or before u0 must reach u1.
  auto it = std::upper_bound(v.begin(), v.end(), std::make_pair(u0, HUGE_VAL));
  return it != v.begin() && std::prev(it)->second >= u1;
}

void CellStrategy::note_stretch_check_passed(std::uint64_t key, int leg, double u0, double u1) const {
  const std::lock_guard<std::mutex> lock(cover_->mutex);
  std::vector<std::pair<double, double>>& v = cover_->stretches[{key, leg}];
  // Merge [u0, u1] with the intervals it meets (touching ones too: their union is one stretch).
  std::vector<std::pair<double, double>> out;
  out.reserve(v.size() + 1);
  std::size_t i = 0;
  while (i < v.size() && v[i].second < u0) out.push_back(v[i++]);
  double lo = u0, hi = u1;
  while (i < v.size() && v[i].first <= hi) {
    lo = std::min(lo, v[i].first);
    hi = std::max(hi, v[i].second);
    ++i;
  }
  out.emplace_back(lo, hi);
  while (i < v.size()) out.push_back(v[i++]);
  v = std::move(out);
}

double CellStrategy::spoke_ratio_bound(int j, double r) const {
  std::call_once(cover_->lengths_once, [this] {
    for (const Spoke& spoke : cell_.roadmap.spokes) cover_->lengths.emplace_back(spoke.path.points);
  });
  return cover_->lengths[j].least_ratio_bound(r);
}

double CellStrategy::proved_speed_ratio(const std::vector<double>& radii) const {
  if (radii.size() != cell_.roadmap.spokes.size()) throw Error("internal error: one radius per spoke expected");
  double ratio = 0;
  for (std::size_t j = 0; j < radii.size(); ++j) {
    if (!(radii[j] > 0) || !std::isfinite(radii[j])) return std::numeric_limits<double>::infinity();
    ratio = std::max(ratio, spoke_ratio_bound(static_cast<int>(j), radii[j]));
  }
  return ratio;
}

double proved_speed_ratio(const Roadmap& roadmap, const std::vector<double>& radii) {
  if (radii.size() != roadmap.spokes.size()) throw Error("internal error: one radius per spoke expected");
  double ratio = 0;
  for (std::size_t j = 0; j < radii.size(); ++j) {
    if (!(radii[j] > 0) || !std::isfinite(radii[j])) return std::numeric_limits<double>::infinity();
    ratio = std::max(ratio, least_ratio_bound(roadmap.spokes[j].path.points, radii[j]));
  }
  return ratio;
}

GuardCell static_guard_cell(const std::vector<Point>& points, int piece, int part, const std::vector<int>& vertices,
                            const Point& at) {
  GuardCell c;
  c.piece = piece;
  c.part = part;
  c.vertices = vertices;
  c.ring = cycle_points(points, vertices);
  c.kind = GuardKind::kStatic;
  c.position = at;
  return c;
}

GuardCell mobile_guard_cell(const std::vector<Point>& points, int piece, const std::vector<int>& vertices,
                            const MobilePlan& m) {
  GuardCell c;
  c.piece = piece;
  c.part = m.part;
  c.vertices = vertices;
  c.ring = cycle_points(points, vertices);
  c.kind = GuardKind::kMobile;
  c.roadmap = m.roadmap;
  c.radii = m.speed.radii;
  c.speed_ratio = m.speed.ratio;
  return c;
}

std::vector<GuardCell> piece_guard_cells(const Report& report, int k) {
  std::vector<GuardCell> cells;
  const std::vector<Point>& pts = report.polygon.vertices;
  const PiecePlan& plan = report.plans[k];
  for (const Guard& guard : plan.guards) {
    const std::vector<int>& vertices =
        plan.plan == PlanKind::kSplit ? plan.parts[guard.part].vertices : report.partition.pieces[k].vertices;
    if (guard.kind == GuardKind::kStatic) {
      cells.push_back(static_guard_cell(pts, k, guard.part, vertices, *guard.position));
      continue;
    }
    for (const MobilePlan& m : report.mobile[k])
      if (m.part == guard.part) cells.push_back(mobile_guard_cell(pts, k, vertices, m));
  }
  return cells;
}

std::vector<GuardCell> guard_cells(const Report& report) {
  std::vector<GuardCell> cells;
  if (!report.cells.empty()) {
    for (const MergedCell& c : report.cells) cells.insert(cells.end(), c.guards.begin(), c.guards.end());
    return cells;
  }
  for (int k = 0; k < static_cast<int>(report.plans.size()); ++k)
    for (GuardCell& c : piece_guard_cells(report, k)) cells.push_back(std::move(c));
  return cells;
}

PolygonStrategy report_strategy(const Report& report) {
  std::vector<GuardCell> cells = guard_cells(report);
  std::vector<char> held;
  if (report.cover_delivered && report.static_cover) {
    // The plan's mobile cells (ids of report.cells) among the guard cells, which list each
    // merged cell's guards in turn.
    std::vector<char> mobile(cells.size(), 0);
    for (int id : report.cover_mobile_cells) {
      int first = 0;
      for (int i = 0; i < id; ++i) first += static_cast<int>(report.cells.at(i).guards.size());
      mobile.at(first) = 1;
    }
    held.assign(cells.size(), 1);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (mobile[i]) {
        held[i] = 0;
        continue;
      }
      cells[i].kind = GuardKind::kStatic;  // not a guard of this plan: it stays put and sees nothing
      cells[i].position = cells[i].ring.front();
      cells[i].speed_ratio = 0;
    }
  }
  PolygonStrategy s(report.polygon.vertices, std::move(cells));
  if (report.cut) s.set_holes(report.cut->outer, report.cut->holes);
  if (!held.empty()) {
    s.set_static_cover(report.static_cover->guards, std::move(held));
    std::vector<std::array<Point, 2>> patrols;
    for (const cover::Patrol& p : report.static_cover->patrols) patrols.push_back({p.a, p.b});
    s.set_patrols(std::move(patrols));
  }
  return s;
}

PolygonStrategy::PolygonStrategy(const std::vector<Point>& polygon, std::vector<GuardCell> cells)
    : polygon_(polygon) {
  std::map<std::pair<int, int>, std::vector<int>> by_edge;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::vector<int>& v = cells[i].vertices;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const int a = v[k], b = v[(k + 1) % v.size()];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(i));
    }
  }
  adjacency_.resize(cells.size());
  for (const auto& [edge, owners] : by_edge)
    if (owners.size() == 2) {
      adjacency_[owners[0]].push_back({owners[1], edge.first, edge.second});
      adjacency_[owners[1]].push_back({owners[0], edge.first, edge.second});
    }
  cells_.reserve(cells.size());
  for (GuardCell& c : cells) cells_.emplace_back(std::move(c));
}

int PolygonStrategy::locate(const Point& x, int hint) const {
  if (hint >= 0) {
    if (cells_[hint].ring().locate(x) >= 0) return hint;
    for (const Neighbour& nb : adjacency_[hint])
      if (cells_[nb.cell].ring().locate(x) >= 0) return nb.cell;
  }
  for (int i = 0; i < size(); ++i)
    if (cells_[i].ring().locate(x) >= 0) return i;
  return -1;
}

std::vector<RoadmapPosition> PolygonStrategy::targets(const Point& x, int at) const {
  std::vector<RoadmapPosition> out(cells_.size());
  // Breadth-first from the intruder's cell: each other cell looks at x through the diagonal
  // toward its parent.
  std::vector<int> via(cells_.size(), -2);
  std::vector<std::pair<int, int>> diagonal(cells_.size(), {-1, -1});
  std::deque<int> queue{at};
  via[at] = -1;
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    for (const Neighbour& nb : adjacency_[i])
      if (via[nb.cell] == -2) {
        via[nb.cell] = i;
        diagonal[nb.cell] = {nb.a, nb.b};
        queue.push_back(nb.cell);
      }
  }
  for (int i = 0; i < size(); ++i) {
    if (cells_[i].cell().kind != GuardKind::kMobile) continue;  // a static guard stays put
    if (i == at || via[i] == -2) {
      out[i] = cells_[i].position_of(x);
      continue;
    }
    const Point p = nearest_on_segment(polygon_[diagonal[i].first], polygon_[diagonal[i].second], x);
    out[i] = cells_[i].position_of(p);
  }
  return out;
}

}  // namespace guardspeed
