#include "cover/visibility_polygon.h"

#include <CGAL/Arr_naive_point_location.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Triangular_expansion_visibility_2.h>

#include <algorithm>

#include "error.h"
#include "geometry/cgal_exact.h"

namespace guardspeed::cover {

namespace {
using Traits = CGAL::Arr_segment_traits_2<cgal::Epeck>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using Expansion = CGAL::Triangular_expansion_visibility_2<Arrangement, CGAL::Tag_true>;
}  // namespace

struct VisibilityOracle::Impl {
  Arrangement floor;
  Arrangement::Face_const_handle face;
  std::unique_ptr<Expansion> expansion;
};

VisibilityOracle::VisibilityOracle(const Polygon& polygon) : impl_(std::make_unique<Impl>()) {
  std::vector<Traits::X_monotone_curve_2> segments;
  const auto add = [&](const std::vector<Point>& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      segments.emplace_back(cgal::to_point(ring[i]), cgal::to_point(ring[(i + 1) % ring.size()]));
  };
  add(polygon.vertices);
  for (const auto& hole : polygon.holes) add(hole);
  CGAL::insert_non_intersecting_curves(impl_->floor, segments.begin(), segments.end());
  // The floor is the face left of the outer ring's first edge (the ring is counter-clockwise).
  const auto a = cgal::to_point(polygon.vertices[0]), b = cgal::to_point(polygon.vertices[1]);
  bool found = false;
  for (auto e = impl_->floor.edges_begin(); e != impl_->floor.edges_end(); ++e) {
    for (auto h : {Arrangement::Halfedge_const_handle(e), Arrangement::Halfedge_const_handle(e->twin())}) {
      if (h->source()->point() == a && h->target()->point() == b) {
        impl_->face = h->face();
        found = true;
      }
    }
    if (found) break;
  }
  if (!found) throw Error(polygon.source + ": internal error: the floor's face was not found");
  impl_->expansion = std::make_unique<Expansion>(impl_->floor);
}

VisibilityOracle::~VisibilityOracle() = default;

VisibilityPolygon VisibilityOracle::visibility(const Point& q) const {
  Arrangement out;
  const auto f = impl_->expansion->compute_visibility(cgal::to_point(q), impl_->face, out);
  VisibilityPolygon vis;
  auto c = f->outer_ccb();
  const auto start = c;
  do {
    vis.ring.push_back(cgal::to_exact(c->source()->point()));
  } while (++c != start);
  vis.ring_d.reserve(vis.ring.size());
  vis.x0 = vis.y0 = 1e300, vis.x1 = vis.y1 = -1e300;
  for (const Point& p : vis.ring) {
    const PointD d = to_double(p);
    vis.ring_d.push_back(d);
    vis.x0 = std::min(vis.x0, d.x), vis.y0 = std::min(vis.y0, d.y);
    vis.x1 = std::max(vis.x1, d.x), vis.y1 = std::max(vis.y1, d.y);
  }
  return vis;
}

}  // namespace guardspeed::cover
