// The one translation unit that instantiates CGAL's constrained triangulation.
#include "geometry/triangulate.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>

#include "error.h"
#include "geometry/cgal_exact.h"
#include "geometry/exact_geometry.h"
#include "io/validate_polygon.h"

namespace guardspeed {

namespace {

[[noreturn]] void report_crossing(const Polygon& polygon, int i) {
  const auto& v = polygon.vertices;
  const int n = polygon.size();
  for (int j = 0; j < n; ++j) {
    if (j == i || (j + 1) % n == i || (i + 1) % n == j) continue;
    if (segments_intersect(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]))
      throw Error(polygon.source + ": self-intersecting boundary: " + describe_edge(polygon, j) +
                  " and " + describe_edge(polygon, i) + " intersect");
  }
  throw Error(polygon.source + ": self-intersecting boundary at " + describe_edge(polygon, i));
}

[[noreturn]] void report_touching(const Polygon& polygon, int i) {
  const auto& v = polygon.vertices;
  const int n = polygon.size();
  for (int w = 0; w < n; ++w) {
    if (w == i || w == (i + 1) % n) continue;
    if (on_segment(v[i], v[(i + 1) % n], v[w]))
      throw Error(polygon.source + ": self-touching boundary: " + describe_vertex(polygon, w) +
                  " lies on " + describe_edge(polygon, i));
  }
  throw Error(polygon.source + ": self-touching boundary at " + describe_edge(polygon, i));
}

template <class K>
typename K::Point_2 to_point(const Point& p);

template <>
CGAL::Epick::Point_2 to_point<CGAL::Epick>(const Point& p) {
  return {p.x.get_d(), p.y.get_d()};
}

template <>
CGAL::Epeck::Point_2 to_point<CGAL::Epeck>(const Point& p) {
  return cgal::to_point(p);
}

template <class K>
Triangulation triangulate_with(const Polygon& polygon) {
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
  using Fbb = CGAL::Triangulation_face_base_with_info_2<int, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;

  const int n = polygon.size();
  std::vector<std::pair<typename K::Point_2, int>> points;
  points.reserve(n);
  for (int i = 0; i < n; ++i) points.emplace_back(to_point<K>(polygon.vertices[i]), i);
  Cdt cdt;
  cdt.insert(points.begin(), points.end());
  if (static_cast<int>(cdt.number_of_vertices()) != n)
    throw Error(polygon.source + ": duplicate vertices reached the triangulation");
  std::vector<typename Cdt::Vertex_handle> handle(n);
  for (auto v : cdt.finite_vertex_handles()) handle[v->info()] = v;

  for (int i = 0; i < n; ++i) {
    try {
      cdt.insert_constraint(handle[i], handle[(i + 1) % n]);
    } catch (const typename Cdt::Intersection_of_constraints_exception&) {
      report_crossing(polygon, i);
    }
  }
  // A constraint through another vertex is split there silently: every boundary edge must
  // remain an edge of the triangulation.
  for (int i = 0; i < n; ++i)
    if (!cdt.is_edge(handle[i], handle[(i + 1) % n])) report_touching(polygon, i);

  // Faces inside the polygon have odd nesting level: the number of constrained edges crossed
  // on the way from the infinite face. For a simple polygon that is level 1.
  for (auto f : cdt.all_face_handles()) f->info() = -1;
  std::deque<typename Cdt::Edge> border;
  auto flood = [&](typename Cdt::Face_handle start, int level) {
    std::deque<typename Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      auto f = queue.front();
      queue.pop_front();
      if (f->info() != -1) continue;
      f->info() = level;
      for (int k = 0; k < 3; ++k) {
        auto g = f->neighbor(k);
        if (g->info() != -1) continue;
        if (cdt.is_constrained(typename Cdt::Edge(f, k)))
          border.emplace_back(f, k);
        else
          queue.push_back(g);
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    auto [f, k] = border.front();
    border.pop_front();
    auto g = f->neighbor(k);
    if (g->info() == -1) flood(g, f->info() + 1);
  }

  Triangulation tri;
  tri.triangles.reserve(n - 2);
  for (auto f : cdt.finite_face_handles())
    if (f->info() == 1)
      tri.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  if (static_cast<int>(tri.triangles.size()) != n - 2)
    throw Error(polygon.source + ": boundary is not simple (triangulation has " +
                std::to_string(tri.triangles.size()) + " inner triangles, expected " +
                std::to_string(n - 2) + ")");
  return tri;
}

}  // namespace

bool coordinates_are_doubles(const Polygon& polygon) {
  for (const Point& p : polygon.vertices)
    if (Rational(p.x.get_d()) != p.x || Rational(p.y.get_d()) != p.y) return false;
  return true;
}

Triangulation triangulate_polygon(const Polygon& polygon) {
  if (coordinates_are_doubles(polygon)) return triangulate_with<CGAL::Epick>(polygon);
  return triangulate_with<CGAL::Epeck>(polygon);
}

}  // namespace guardspeed
