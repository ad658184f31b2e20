#include "kernel_identity.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <sstream>

#include "geometry/exact_geometry.h"
#include "geometry/star_region.h"

namespace guardspeed::test {

namespace {

using K = CGAL::Epeck;
using Polygon2 = CGAL::Polygon_2<K>;
using PolygonSet = CGAL::Polygon_set_2<K>;

K::FT ft(const Rational& r) { return K::FT(r); }

Polygon2 to_cgal(const std::vector<Point>& ring) {
  Polygon2 p;
  for (const Point& q : ring) p.push_back(K::Point_2(ft(q.x), ft(q.y)));
  return p;
}

Rational area_of(const PolygonSet& set) {
  std::vector<CGAL::Polygon_with_holes_2<K>> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  K::FT total = 0;
  for (const auto& pwh : parts) {
    total += pwh.outer_boundary().area();
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) total += h->area();  // holes are CW
  }
  return CGAL::exact(total);
}

}  // namespace

Rational exact_area(const std::vector<Point>& ring) { return abs(twice_signed_area(ring)) / 2; }

std::string kernel_identity_failure(const std::vector<Point>& points, const std::vector<int>& cycle) {
  const PieceGeometry g = analyse_piece(points, cycle);
  const std::vector<Point> kernel = exact_kernel(points, cycle);
  if (g.kernel_empty() != kernel.empty()) return "analyse_piece and exact_kernel disagree on emptiness";
  std::vector<std::vector<Point>> stars;
  for (std::size_t i = 0; i < cycle.size(); ++i)
    if (std::find(g.reflex.begin(), g.reflex.end(), cycle[i]) != g.reflex.end())
      stars.push_back(exact_star_region(points, cycle, static_cast<int>(i)));
  const std::vector<Point> piece = cycle_points(points, cycle);
  try {
    PolygonSet all(to_cgal(piece));
    for (const auto& s : stars) {
      const Polygon2 p = to_cgal(s);
      if (!p.is_simple()) return "a star region is not a simple polygon";
      if (p.orientation() != CGAL::COUNTERCLOCKWISE) return "a star region is not counter-clockwise";
      all.intersection(p);
    }
    const Rational inter = area_of(all);
    const Rational k_area = kernel.size() >= 3 ? exact_area(kernel) : Rational(0);
    std::ostringstream why;
    if (inter != k_area) {
      why << "area of the intersection of star regions " << inter.get_d() << " != kernel area "
          << k_area.get_d();
      return why.str();
    }
    if (k_area > 0) {
      PolygonSet k(to_cgal(kernel));
      k.intersection(all);
      if (area_of(k) != k_area) return "the kernel is not inside the intersection of star regions";
    }
    // Closed sets: every kernel vertex (also of a degenerate kernel) lies in every star region.
    for (const Point& v : kernel)
      for (const auto& s : stars)
        if (locate_in_polygon(s, v) < 0) return "a kernel vertex lies outside a star region";
  } catch (const std::exception& e) {
    return std::string("CGAL: ") + e.what();
  }
  return "";
}

}  // namespace guardspeed::test
