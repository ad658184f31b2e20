#pragma once
/// @file exact_geometry.h
/// Small exact predicates on rational points, for validation, diagonal tests and checks.
/// Heavy constructions (star regions, kernels) live in star_region.cpp with CGAL Epeck.
#include <vector>

#include "types.h"

namespace guardspeed {

/// The doubles of p - origin (exact difference, then truncated like to_double): coordinates in a
/// frame at `origin`, for the filters of many points of one region.
PointD frame_double(const Point& p, const Point& origin);

/// Sign of the cross product (b - a) x (c - a): +1 left turn, -1 right turn, 0 collinear.
int orientation(const Point& a, const Point& b, const Point& c);

/// The orientation of the doubles of three points (as truncated by Rational::get_d) when the
/// floating-point filter of orientation() can decide it, otherwise 2.
int orientation_filter(const PointD& a, const PointD& b, const PointD& c);

/// The sign of the dot product (b - a) . (c - a) of the doubles of three points (as truncated by
/// Rational::get_d) when a floating-point filter can decide it, otherwise 2. (The same sum of two
/// products of differences as the orientation, so the same error bound.)
int dot_sign_filter(const PointD& a, const PointD& b, const PointD& c);

/// orientation() with the points' doubles given (to_double of each, or of each minus one common
/// exact origin): the filter on them, exact only where it cannot decide.
int orientation(const Point& a, const PointD& ad, const Point& b, const PointD& bd, const Point& c, const PointD& cd);

/// Sign of the signed area of a ring (+1 counter-clockwise), with a floating-point filter.
int area_sign(const std::vector<Point>& ring);

/// Twice the signed area of a ring (positive when counter-clockwise).
Rational twice_signed_area(const std::vector<Point>& ring);

/// Twice the signed area of the sub-polygon `cycle` (indices into `pts`).
Rational twice_signed_area(const std::vector<Point>& pts, const std::vector<int>& cycle);

/// True when p lies on the closed segment [a, b].
bool on_segment(const Point& a, const Point& b, const Point& p);

/// on_segment() with the points' doubles given (as for the cached orientation()).
bool on_segment(const Point& a, const PointD& ad, const Point& b, const PointD& bd, const Point& p, const PointD& pd);

/// True when the closed segments [a, b] and [c, d] share a point.
bool segments_intersect(const Point& a, const Point& b, const Point& c, const Point& d);
/// The same with the points' doubles given (as for the cached orientation()).
bool segments_intersect(const Point& a, const PointD& ad, const Point& b, const PointD& bd, const Point& c,
                        const PointD& cd, const Point& d, const PointD& dd);

/// Where p lies with respect to the closed polygon `ring`: +1 inside, 0 on the boundary, -1 outside.
int locate_in_polygon(const std::vector<Point>& ring, const Point& p);

/// locate_in_polygon with the doubles of the ring and of p given (to_double of each), so that
/// repeated queries do not convert them again.
int locate_in_polygon(const std::vector<Point>& ring, const std::vector<PointD>& ring_d, const Point& p,
                      const PointD& pd);

/// True when the closed segment [p, q] lies in the closed polygon `ring` (any orientation).
/// The segment may run along edges and through vertices (closed-set visibility, model §2).
bool segment_in_polygon(const std::vector<Point>& ring, const Point& p, const Point& q);

/// True when the closed segment [p, q] misses the open interior of the polygon `ring` (any
/// orientation): it may touch the ring, run along it or through its vertices, but never enter
/// it. For holes: the segment stays in the floor. Exact; O(m log m).
bool segment_avoids_interior(const std::vector<Point>& ring, const Point& p, const Point& q);

/// The point of the closed segment [a, b] nearest to x (exact).
Point nearest_on_segment(const Point& a, const Point& b, const Point& x);
/// |x - nearest_on_segment(a, b, x)|^2, exactly, without building the nearest point.
Rational squared_distance_to_segment(const Point& a, const Point& b, const Point& x);

/// Euclidean length of a segment, to within 2^-40 relative: from the doubles when they are
/// certainly that accurate (their truncation error is small against the difference), from the
/// exact difference otherwise. `ad`, `bd` are to_double(a), to_double(b).
double segment_length(const Point& a, const PointD& ad, const Point& b, const PointD& bd);
inline double segment_length(const Point& a, const Point& b) {
  return segment_length(a, to_double(a), b, to_double(b));
}

/// Rigorous upper bounds in doubles (round-to-nearest arithmetic, checked exactly): each returns
/// a double at least the exact value, and at most a few ulps above it.
/// |b - a|, from the exact squared length.
double segment_length_up(const Point& a, const Point& b);
/// The length of the polyline through `points`.
double path_length_up(const std::vector<Point>& points);
/// The least double q with q * r >= the exact length of the polyline through `points` (r > 0,
/// finite), decided exactly for one segment (squares compared) and with square roots bounded to
/// 2^-200 for several; where that cannot decide, a double a few ulps above. So a claim one ulp
/// lower is false (docs/proof.md, Speed).
double least_ratio_bound(const std::vector<Point>& points, double r);

/// The exact length of one polyline, kept to answer least_ratio_bound at many radii: the same
/// answers, with its squared legs and square-root bounds computed once (a zone search proves
/// one spoke at a dozen radii).
class PathLengthBounds {
 public:
  explicit PathLengthBounds(const std::vector<Point>& points);
  /// path_length_up(points).
  double upper() const { return upper_; }
  /// least_ratio_bound(points, r), exactly.
  double least_ratio_bound(double r) const;

 private:
  /// 1: the polyline is at most `bound` long; 0: longer; -1: not decided at this precision.
  int length_at_most(const Rational& bound) const;
  std::vector<Rational> squares_;
  Rational lo_, hi_;  // sums of the legs' square roots bounded below and above (two legs or more)
  double upper_ = 0;
};
/// a + b, a * b and a / b for finite a, b >= 0 (b > 0 for the quotient).
double add_up(double a, double b);
double mul_up(double a, double b);
double div_up(double a, double b);

/// The double nearest to an exact rational (ties to even), for output: GMP's get_d truncates
/// toward zero, so 49/5 would print as 9.799999999999999. Stages keep using to_double (its error
/// bound is what the filters assume).
double nearest_double(const Rational& q);
PointD nearest_double(const Point& p);

/// Floating-point distances (plain doubles, no exactness claimed).
double distance(const PointD& a, const PointD& b);
/// From x to the closed segment [a, b]: clamped foot of the perpendicular, then hypot.
double distance_to_segment(const PointD& a, const PointD& b, const PointD& x);

/// A ring with its floating-point coordinates cached, for many exact queries against it (the
/// filters of orientation() run on the cached doubles; exact arithmetic only where they cannot
/// decide). Same answers as locate_in_polygon and segment_in_polygon.
class FilteredRing {
 public:
  FilteredRing() = default;
  explicit FilteredRing(std::vector<Point> ring);
  const std::vector<Point>& points() const { return ring_; }
  /// The cached doubles of points() (GMP-truncated, each within 2^-52 of its magnitude).
  const std::vector<PointD>& points_d() const { return ring_d_; }
  bool empty() const { return ring_.empty(); }
  /// +1 inside, 0 on the boundary, -1 outside; `pd` is to_double(p).
  int locate(const Point& p, const PointD& pd) const;
  int locate(const Point& p) const { return locate(p, to_double(p)); }
  /// True when the closed segment [p, q] lies in the closed polygon.
  bool contains_segment(const Point& p, const PointD& pd, const Point& q, const PointD& qd) const;

 private:
  std::vector<Point> ring_;
  std::vector<PointD> ring_d_;
  int sign_ = 0;  // the ring's orientation for the contact tests (0: they do not apply)
};

/// The floating-point bounding box of a ring.
struct BoxD {
  double x0, y0, x1, y1;
};
BoxD bounding_box(const std::vector<Point>& ring);

/// The vertices of `cycle` (indices into `pts`) as points.
std::vector<Point> cycle_points(const std::vector<Point>& pts, const std::vector<int>& cycle);

}  // namespace guardspeed
