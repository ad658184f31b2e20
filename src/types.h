#pragma once
/// @file types.h
/// Plain data handed from one stage to the next (docs/model.md §1-§3).
/// Coordinates are exact rationals (GMP); no CGAL type appears here.
#include <gmpxx.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace guardspeed {

using Rational = mpq_class;

/// An exact point of the plane.
struct Point {
  Rational x, y;

  Point() = default;
  Point(Rational px, Rational py) : x(std::move(px)), y(std::move(py)) {}
  Point(const Point&) = default;
  Point& operator=(const Point&) = default;
  // mpq_class's move constructor is not marked noexcept: it re-initialises the source to 0/1,
  // which may allocate, but GMP aborts rather than throws when memory runs out. Without these,
  // std::vector<Point> copied every coordinate, limbs and all, each time it grew.
  Point(Point&& o) noexcept : x(std::move(o.x)), y(std::move(o.y)) {}
  Point& operator=(Point&& o) noexcept {
    x = std::move(o.x);
    y = std::move(o.y);
    return *this;
  }
};
static_assert(std::is_nothrow_move_constructible_v<Point>);
inline bool operator==(const Point& a, const Point& b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(const Point& a, const Point& b) { return !(a == b); }
/// Lexicographic order (x, then y).
inline bool operator<(const Point& a, const Point& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

/// A floating-point point, for output only.
struct PointD {
  double x = 0, y = 0;
};
/// q.get_d() (GMP's: truncated toward zero), without its division where the denominator is a
/// power of two (the input's coordinates, and their midpoints): the numerator truncated to a
/// double (also toward zero), times an exact power of two, is the same double while it stays
/// in the normal range (checked; else GMP's own).
inline double to_double(const Rational& q) {
  const mpz_srcptr num = mpq_numref(q.get_mpq_t()), den = mpq_denref(q.get_mpq_t());
  const std::size_t den_bits = mpz_sizeinbase(den, 2);
  if (mpz_scan1(den, 0) == den_bits - 1) {
    const long shift = static_cast<long>(den_bits) - 1;
    const long num_bits = static_cast<long>(mpz_sizeinbase(num, 2));
    if (mpz_sgn(num) == 0) return 0.0;
    if (num_bits <= 1000 && num_bits - shift > -1000) return std::ldexp(mpz_get_d(num), static_cast<int>(-shift));
  }
  return q.get_d();
}
inline PointD to_double(const Point& p) { return {to_double(p.x), to_double(p.y)}; }

/// The floor-plan formats guardspeed reads.
enum class InputFormat { kPol, kPoly, kWkt, kGeoJson, kCsv, kGraphml, kGdal };

/// A ring exactly as read from a file: any orientation, possibly invalid.
struct RawPolygon {
  std::vector<Point> ring;
  std::vector<std::vector<Point>> holes;  ///< inner rings (obstacles), as read
  std::string source;  ///< file name, used in error messages
  InputFormat format = InputFormat::kPol;
  /// What the reader dropped or assumed, one line each (a WKT POLYGON Z's heights).
  std::vector<std::string> notes;
  std::string sha256;  ///< of the bytes read (before any xz decompression)
  /// The plan's name in a file of many (a feature's id or --name-field value, a part's number);
  /// empty for a file of one plan.
  std::string name;
  /// The input's coordinate reference system ("EPSG:n") and length unit ("m", "ft"), where it
  /// states them; empty otherwise.
  std::string crs, units;
};

/// A validated simple polygon: >= 3 vertices, no duplicates, non-zero area, counter-clockwise.
/// Collinear vertices are kept: they are vertices of the floor plan.
struct Polygon {
  std::vector<Point> vertices;  ///< counter-clockwise, closing vertex not repeated
  std::string source;           ///< file name, for messages
  std::vector<std::string> notes;  ///< the reader's notes (RawPolygon::notes)
  std::string sha256;              ///< RawPolygon::sha256
  std::string name, crs, units;    ///< RawPolygon::name, crs, units
  bool reversed = false;        ///< true when the input ring was clockwise
  /// Holes (obstacles strictly inside, pairwise disjoint), each clockwise, closing vertex not
  /// repeated; empty for a simple polygon. The stages after validation see the cut polygon
  /// (cut_holes.h), whose `holes` is empty.
  std::vector<std::vector<Point>> holes;
  /// Per hole: true when the input ring was counter-clockwise (it was reversed).
  std::vector<bool> holes_reversed;
  /// The stages see the input's coordinates times 2^frame_exponent (exact; 0 for plans spanning
  /// 2^-20 to 2^40): a similar polygon, so the plan's guards and speed ratios are the input's.
  int frame_exponent = 0;
  /// The index this vertex had in the input ring (before any reversal).
  int input_index(int i) const {
    return reversed ? static_cast<int>(vertices.size()) - 1 - i : i;
  }
  int size() const { return static_cast<int>(vertices.size()); }
};

/// A triangulation of a polygon using its vertices only (diagonals, no Steiner points).
struct Triangulation {
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise vertex indices
};

/// A diagonal between two polygon vertices, `a < b`.
struct Diagonal {
  int a = 0, b = 0;
};
inline bool operator==(const Diagonal& l, const Diagonal& r) { return l.a == r.a && l.b == r.b; }

/// A piece of the minimal partition (model §1).
struct Piece {
  std::vector<int> vertices;   ///< counter-clockwise polygon-vertex indices, smallest first
  std::vector<int> triangles;  ///< indices into Triangulation::triangles
  bool leftover = false;       ///< the one piece of 3-5 edges, if any
};

/// How the partition chooses the next diagonal to cut (model §1).
enum class PartitionRule {
  kHybrid,      ///< post-order rule while >= 12 edges remain, fewest-arcs rule for 10-11 (default)
  kFewestArcs,  ///< O'Rourke: always the side with the fewest arcs >= 5 (quadratic; for study)
  kLeafRooted,  ///< post-order from a leaf root only (can reach floor(n/3); for study)
  kOrthogonal,  ///< orthogonal polygons: convex quadrilaterals in groups of 2-4 (model §7)
};

/// Pieces plus the diagonals cut between them.
struct Partition {
  std::vector<Piece> pieces;
  std::vector<Diagonal> cuts;
};

/// The star region S(O) of a reflex vertex O of a piece (model §2), as the closure of its
/// interior: a polygon star-shaped from O, not convex in general. It is computed exactly;
/// these coordinates are its floating-point rendering (exact_star_region gives rationals).
struct StarRegion {
  int reflex = -1;               ///< polygon-vertex index of O
  std::vector<PointD> boundary;  ///< counter-clockwise, starts at O
  double area = 0;
};

/// Reflex vertices, star regions and kernel of one sub-polygon (model §2). Every decision
/// (reflexness, kernel emptiness, the guard point) is exact; rings are rendered as doubles.
struct PieceGeometry {
  std::vector<int> reflex;                ///< polygon-vertex indices, reflex in the piece
  std::vector<StarRegion> star_regions;   ///< one per reflex vertex, same order
  std::vector<PointD> kernel;             ///< convex, counter-clockwise; empty when the kernel is
  double kernel_area = 0;                 ///< 0 for an empty or degenerate kernel
  std::optional<Point> kernel_point;      ///< an exact point of the kernel, interior if it has area
  bool kernel_empty() const { return !kernel_point.has_value(); }
};

enum class PlanKind { kStatic, kMobile, kSplit };
enum class GuardKind { kStatic, kMobile };

/// A guard of a piece. Static guards have a position; a mobile guard's roadmap is a later stage.
struct Guard {
  GuardKind kind = GuardKind::kStatic;
  std::optional<Point> position;  ///< static guards only
  int part = 0;                   ///< which part of a split piece it serves (0 otherwise)
};

/// A path inside a piece: exact corner points and its Euclidean length.
struct Path {
  std::vector<Point> points;
  double length = 0;
};

/// A spoke of a mobile guard's roadmap (model §4): from the hub to a point of S(corner).
struct Spoke {
  int corner = -1;  ///< polygon-vertex index of the reflex corner C_j
  Path path;        ///< from the hub to the spoke's end b_j (path.points.back())
};

/// The hub-and-spoke roadmap of a mobile guard (model §4).
struct Roadmap {
  Point hub;
  std::vector<Spoke> spokes;
  std::string builder = "exact";  ///< which builder made the legs
};

/// One side of a split 9-gon, planned on its own.
struct PiecePart {
  std::vector<int> vertices;  ///< counter-clockwise polygon-vertex indices
  PieceGeometry geometry;
  PlanKind plan = PlanKind::kStatic;  ///< kStatic or kMobile
};

/// The guard plan of one piece (model §3).
struct PiecePlan {
  PlanKind plan = PlanKind::kStatic;
  PieceGeometry geometry;                ///< of the whole piece
  std::optional<Diagonal> split;         ///< kSplit only
  std::vector<PiecePart> parts;          ///< kSplit only: small side first (more after re-planning)
  std::vector<Diagonal> replan_cuts;     ///< diagonals cut by re-planning (verification), if any
  std::vector<Guard> guards;
};

}  // namespace guardspeed
