#include "cgal_cdt_baseline.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "geometry/cgal_exact.h"
#include "geometry/triangulate.h"

namespace guardspeed::bench {

namespace {

template <class K, class ToPoint>
std::size_t cdt(const Polygon& polygon, ToPoint to_point) {
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Default, CGAL::No_constraint_intersection_tag>;
  std::vector<typename K::Point_2> points;
  points.reserve(polygon.vertices.size());
  for (const Point& p : polygon.vertices) points.push_back(to_point(p));
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t i = 0; i < points.size(); ++i) edges.emplace_back(i, (i + 1) % points.size());
  Cdt t;
  t.insert_constraints(points.begin(), points.end(), edges.begin(), edges.end());
  return t.number_of_faces();
}

}  // namespace

std::size_t cgal_cdt_only(const Polygon& polygon) {
  if (coordinates_are_doubles(polygon))
    return cdt<CGAL::Epick>(polygon, [](const Point& p) { return CGAL::Epick::Point_2(p.x.get_d(), p.y.get_d()); });
  return cdt<CGAL::Epeck>(polygon, [](const Point& p) { return cgal::to_point(p); });
}

}  // namespace guardspeed::bench
