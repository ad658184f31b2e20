#include "exact_roadmap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geodesic.h"
#include "geometry/exact_geometry.h"

namespace guardspeed::roadmap {

namespace {

/// The star regions with their doubles, for the many containment tests of candidate hubs.
struct Regions {
  explicit Regions(const std::vector<std::vector<Point>>& rings) : rings(rings) {
    for (const std::vector<Point>& r : rings) {
      d.emplace_back();
      for (const Point& p : r) d.back().push_back(to_double(p));
    }
  }
  bool holds(std::size_t j, const Point& p, const PointD& pd) const { return locate_in_polygon(rings[j], d[j], p, pd) >= 0; }
  const std::vector<std::vector<Point>>& rings;
  std::vector<std::vector<PointD>> d;
};

Roadmap spokes_from(const PieceGeodesics& geo, const Point& hub, const std::vector<int>& reflex,
                    const Regions& regions) {
  const std::vector<std::vector<Point>>& star_regions = regions.rings;
  const PointD hd = to_double(hub);
  Roadmap r;
  r.hub = hub;
  for (std::size_t j = 0; j < star_regions.size(); ++j) {
    if (regions.holds(j, hub, hd)) continue;  // h sees around C_j already
    Spoke s;
    s.corner = reflex[j];
    s.path = geo.shortest_path(std::vector<Point>{hub}, star_regions[j]);
    if (s.path.points.size() == 1) s.path.points.insert(s.path.points.begin(), hub);
    r.spokes.push_back(std::move(s));
  }
  return r;
}

/// Floating-point distance from p to the closed polygon with doubles `ring` (0 inside).
double distance_to_region(const PointD& p, const std::vector<PointD>& ring) {
  bool in = false;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const PointD &a = ring[i], &b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
    d = std::min(d, distance_to_segment(a, b, p));
  }
  return in ? 0 : d;
}

/// The roadmap at hub h with a straight spoke of Euclidean length to every star region that does
/// not hold h (for a lower bound on the score only: its paths are not legs).
Roadmap straight_spokes(const Point& hub, const std::vector<int>& reflex, const Regions& regions) {
  const std::vector<std::vector<Point>>& star_regions = regions.rings;
  Roadmap r;
  r.hub = hub;
  const PointD h = to_double(hub);
  for (std::size_t j = 0; j < star_regions.size(); ++j) {
    if (regions.holds(j, hub, h)) continue;
    Spoke s;
    s.corner = reflex[j];
    s.path.points = {hub};
    s.path.length = distance_to_region(h, regions.d[j]);
    r.spokes.push_back(std::move(s));
  }
  return r;
}

}  // namespace

Roadmap build_exact_roadmap(const std::vector<Point>& points, const std::vector<int>& cycle,
                            const std::vector<int>& reflex,
                            const std::vector<std::vector<Point>>& star_regions,
                            const RoadmapScore& score) {
  return *build_exact_roadmap_within(points, cycle, reflex, star_regions, score,
                                     std::numeric_limits<double>::infinity());
}

std::optional<Roadmap> build_exact_roadmap_within(const std::vector<Point>& points, const std::vector<int>& cycle,
                                                  const std::vector<int>& reflex,
                                                  const std::vector<std::vector<Point>>& star_regions,
                                                  const RoadmapScore& score, double limit) {
  const PieceGeodesics geo(cycle_points(points, cycle));
  const Regions regions(star_regions);
  std::vector<Point> candidates;
  const std::size_t k = star_regions.size();
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j) {
      if (auto p = common_point(star_regions[i], star_regions[j])) {
        candidates.push_back(*p);
        continue;
      }
      const Path p = geo.shortest_path(star_regions[i], star_regions[j]);
      candidates.push_back(p.points.front());
      candidates.push_back(p.points.back());
    }
  if (candidates.empty()) candidates.push_back(star_regions.front().front());
  // A lower bound on each candidate's score: the score of straight spokes as long as the
  // Euclidean distance from the hub to each star region (no leg is shorter, and the score does
  // not fall as a leg grows). Candidates are tried in the order of their bounds, and those whose
  // bound already exceeds the best score are never built: the same winner as trying them all
  // (equal scores still go to the earlier candidate).
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(candidates.size());
  for (std::size_t c = 0; c < candidates.size(); ++c)
    order.emplace_back(score(straight_spokes(candidates[c], reflex, regions)) * (1 - 1e-9), c);
  std::sort(order.begin(), order.end());
  Roadmap best;
  double best_score = 0;
  std::size_t best_c = 0;
  bool have = false;
  for (const auto& [bound, c] : order) {
    if (have && bound > best_score) break;
    // Every candidate left scores above its bound, so above `limit`: if the best so far does
    // too, so does the winner.
    if (bound > limit && (!have || best_score > limit)) return std::nullopt;
    Roadmap r = spokes_from(geo, candidates[c], reflex, regions);
    const double s = score(r);
    if (!have || s < best_score || (s == best_score && c < best_c)) {
      best = std::move(r);
      best_score = s;
      best_c = c;
      have = true;
    }
  }
  if (limit < std::numeric_limits<double>::infinity() && !(best_score <= limit)) return std::nullopt;
  return best;
}

}  // namespace guardspeed::roadmap
