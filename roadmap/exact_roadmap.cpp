#include "exact_roadmap.h"

#include "exact_geometry.h"
#include "geodesic.h"

namespace guardspeed::roadmap {

namespace {

Roadmap spokes_from(const PieceGeodesics& geo, const Point& hub, const std::vector<int>& reflex,
                    const std::vector<std::vector<Point>>& star_regions) {
  Roadmap r;
  r.hub = hub;
  for (std::size_t j = 0; j < star_regions.size(); ++j) {
    if (locate_in_polygon(star_regions[j], hub) >= 0) continue;  // h sees around C_j already
    Spoke s;
    s.corner = reflex[j];
    s.path = geo.shortest_path(std::vector<Point>{hub}, star_regions[j]);
    if (s.path.points.size() == 1) s.path.points.insert(s.path.points.begin(), hub);
    r.spokes.push_back(std::move(s));
  }
  return r;
}

}  // namespace

Roadmap build_exact_roadmap(const std::vector<Point>& points, const std::vector<int>& cycle,
                            const std::vector<int>& reflex,
                            const std::vector<std::vector<Point>>& star_regions,
                            const RoadmapScore& score) {
  const PieceGeodesics geo(cycle_points(points, cycle));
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
  Roadmap best;
  double best_score = 0;
  bool have = false;
  for (const Point& h : candidates) {
    Roadmap r = spokes_from(geo, h, reflex, star_regions);
    const double s = score(r);
    if (!have || s < best_score) {
      best = std::move(r);
      best_score = s;
      have = true;
    }
  }
  return best;
}

}  // namespace guardspeed::roadmap
