// The one translation unit that instantiates CGAL's constrained triangulation.
#include "geometry/triangulate.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <deque>
#include <sstream>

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

/// A constrained Delaunay triangulation whose vertices carry their polygon index and whose faces
/// carry their nesting level; crossing constraints throw.
template <class K>
using CdtFor = CGAL::Constrained_Delaunay_triangulation_2<
    K,
    CGAL::Triangulation_data_structure_2<
        CGAL::Triangulation_vertex_base_with_info_2<int, K>,
        CGAL::Constrained_triangulation_face_base_2<K, CGAL::Triangulation_face_base_with_info_2<int, K>>>,
    CGAL::No_constraint_intersection_tag>;

/// Sets every face's info to its nesting level: the number of constrained edges crossed on the
/// way from the infinite face (breadth-first, level by level).
template <class Cdt>
void mark_nesting_levels(Cdt& cdt) {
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
}

template <class K>
Triangulation triangulate_with(const Polygon& polygon) {
  using Cdt = CdtFor<K>;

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
  mark_nesting_levels(cdt);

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

/// Rings of a polygon with holes in one numbering: the outer ring's vertices, then each hole's.
struct RingLayout {
  const Polygon& polygon;
  std::vector<int> start;  ///< first index of ring r; start.back() is the total
  explicit RingLayout(const Polygon& p) : polygon(p) {
    start.push_back(0);
    start.push_back(p.size());
    for (const auto& h : p.holes) start.push_back(start.back() + static_cast<int>(h.size()));
  }
  int total() const { return start.back(); }
  int rings() const { return static_cast<int>(start.size()) - 1; }
  int ring_of(int v) const { return static_cast<int>(std::upper_bound(start.begin(), start.end(), v) - start.begin()) - 1; }
  const std::vector<Point>& ring(int r) const { return r == 0 ? polygon.vertices : polygon.holes[r - 1]; }
  const Point& point(int v) const { const int r = ring_of(v); return ring(r)[v - start[r]]; }
  int next(int v) const {
    const int r = ring_of(v);
    return v + 1 == start[r + 1] ? start[r] : v + 1;
  }
  static std::string name(int r) { return r == 0 ? "the outer ring" : "hole " + std::to_string(r); }
  /// The index of vertex v in its ring as the input gave it (before any reversal).
  int input_index(int v) const {
    const int r = ring_of(v), i = v - start[r], m = start[r + 1] - start[r];
    const bool reversed = r == 0 ? polygon.reversed : polygon.holes_reversed[r - 1];
    return reversed ? m - 1 - i : i;
  }
  std::string vertex(int v) const {
    const PointD d = input_coordinates(polygon, point(v));
    std::ostringstream s;
    s << name(ring_of(v)) << " vertex " << input_index(v) << " (" << d.x << ", " << d.y << ")";
    return s.str();
  }
  std::string edge(int v) const {
    int a = input_index(v), b = input_index(next(v));
    const int m = start[ring_of(v) + 1] - start[ring_of(v)];
    if (a > b && !(a == m - 1 && b == 0)) std::swap(a, b);
    return name(ring_of(v)) + " edge " + std::to_string(a) + "-" + std::to_string(b);
  }
  std::string where(int v) const {
    const PointD d = input_coordinates(polygon, point(v));
    std::ostringstream s;
    s << "(" << d.x << ", " << d.y << ")";
    return s.str();
  }
};

[[noreturn]] void report_ring_crossing(const RingLayout& L, int i) {
  for (int j = 0; j < L.total(); ++j) {
    if (j == i || L.next(j) == i || L.next(i) == j) continue;
    if (segments_intersect(L.point(i), L.point(L.next(i)), L.point(j), L.point(L.next(j)))) {
      const int ri = L.ring_of(i), rj = L.ring_of(j);
      const std::string what = ri == rj ? (ri == 0 ? "self-intersecting boundary" : L.name(ri) + " crosses itself")
                                        : L.name(std::max(ri, rj)) + " crosses " + L.name(std::min(ri, rj));
      throw Error(L.polygon.source + ": " + what + ": " + L.edge(j) + " and " + L.edge(i) + " intersect");
    }
  }
  throw Error(L.polygon.source + ": rings intersect at " + L.edge(i));
}

[[noreturn]] void report_ring_touching(const RingLayout& L, int i) {
  for (int w = 0; w < L.total(); ++w) {
    if (w == i || w == L.next(i)) continue;
    if (on_segment(L.point(i), L.point(L.next(i)), L.point(w))) {
      const int ri = L.ring_of(i), rw = L.ring_of(w);
      if (ri == rw)
        throw Error(L.polygon.source + ": " + (ri == 0 ? "self-touching boundary" : L.name(ri) + " touches itself") +
                    ": " + L.vertex(w) + " lies on " + L.edge(i));
      throw Error(L.polygon.source + ": " + L.name(std::max(ri, rw)) + " touches " + L.name(std::min(ri, rw)) +
                  " at " + L.where(w) + ": " + L.vertex(w) + " lies on " + L.edge(i));
    }
  }
  throw Error(L.polygon.source + ": rings touch at " + L.edge(i));
}

template <class K>
Triangulation triangulate_holes_with(const Polygon& polygon) {
  using Cdt = CdtFor<K>;

  const RingLayout L(polygon);
  const int n = L.total();
  std::vector<std::pair<typename K::Point_2, int>> points;
  points.reserve(n);
  for (int i = 0; i < n; ++i) points.emplace_back(to_point<K>(L.point(i)), i);
  Cdt cdt;
  cdt.insert(points.begin(), points.end());
  std::vector<typename Cdt::Vertex_handle> handle(n);
  for (auto v : cdt.finite_vertex_handles()) handle[v->info()] = v;
  if (static_cast<int>(cdt.number_of_vertices()) != n) {
    // Two rings share a point (a ring's own duplicates were refused by validation).
    for (int i = 0; i < n; ++i) {
      const int j = handle[i] != typename Cdt::Vertex_handle() ? handle[i]->info() : -1;
      if (j == i) continue;
      int other = j;
      if (other < 0)
        for (int k = 0; k < n && other < 0; ++k)
          if (k != i && L.point(k) == L.point(i)) other = k;
      if (other < 0) continue;
      const int ri = L.ring_of(i), ro = L.ring_of(other);
      throw Error(polygon.source + ": " + L.name(std::max(ri, ro)) + " touches " + L.name(std::min(ri, ro)) + " at " +
                  L.where(i) + " (" + L.vertex(std::min(i, other)) + " and " + L.vertex(std::max(i, other)) + ")");
    }
    throw Error(polygon.source + ": two rings share a vertex");
  }
  for (int i = 0; i < n; ++i) {
    try {
      cdt.insert_constraint(handle[i], handle[L.next(i)]);
    } catch (const typename Cdt::Intersection_of_constraints_exception&) {
      report_ring_crossing(L, i);
    }
  }
  for (int i = 0; i < n; ++i)
    if (!cdt.is_edge(handle[i], handle[L.next(i)])) report_ring_touching(L, i);
  // Rings neither cross nor touch: one vertex of a hole tells where the whole hole lies.
  for (int r = 1; r < L.rings(); ++r)
    if (locate_in_polygon(polygon.vertices, L.ring(r)[0]) < 0)
      throw Error(polygon.source + ": " + L.name(r) + " lies outside the outer ring");

  // The floor is nesting level 1, holes 2; a ring inside a hole makes level 3.
  mark_nesting_levels(cdt);
  bool nested = false;
  Triangulation tri;
  const int h = L.rings() - 1;
  tri.triangles.reserve(n + 2 * h - 2);
  for (auto f : cdt.finite_face_handles()) {
    if (f->info() >= 3) nested = true;
    if (f->info() == 1)
      tri.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  if (nested) {
    for (int a = 1; a < L.rings(); ++a)
      for (int b = 1; b < L.rings(); ++b)
        if (a != b && locate_in_polygon(L.ring(b), L.ring(a)[0]) > 0)
          throw Error(polygon.source + ": " + L.name(a) + " lies inside " + L.name(b) +
                      " (nested rings: an island inside a hole is not supported)");
    throw Error(polygon.source + ": rings are nested");
  }
  if (static_cast<int>(tri.triangles.size()) != n + 2 * h - 2)
    throw Error(polygon.source + ": rings are not simple and disjoint (triangulation has " +
                std::to_string(tri.triangles.size()) + " inner triangles, expected " +
                std::to_string(n + 2 * h - 2) + ")");
  return tri;
}

}  // namespace

bool coordinates_are_doubles(const Polygon& polygon) {
  for (const Point& p : polygon.vertices)
    if (Rational(p.x.get_d()) != p.x || Rational(p.y.get_d()) != p.y) return false;
  return true;
}

Triangulation triangulate_polygon(const Polygon& polygon) {
  if (!polygon.holes.empty()) {
    bool doubles = coordinates_are_doubles(polygon);
    for (const auto& hole : polygon.holes)
      for (const Point& p : hole)
        doubles = doubles && Rational(p.x.get_d()) == p.x && Rational(p.y.get_d()) == p.y;
    return doubles ? triangulate_holes_with<CGAL::Epick>(polygon) : triangulate_holes_with<CGAL::Epeck>(polygon);
  }
  if (coordinates_are_doubles(polygon)) return triangulate_with<CGAL::Epick>(polygon);
  return triangulate_with<CGAL::Epeck>(polygon);
}

}  // namespace guardspeed
