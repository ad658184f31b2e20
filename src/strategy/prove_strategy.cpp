#include "strategy/prove_strategy.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <unordered_map>

#include "geometry/dyadic.h"
#include "geometry/exact_geometry.h"
#include "stop.h"

namespace guardspeed {

std::string proof_verdict_name(ProofVerdict v) {
  switch (v) {
    case ProofVerdict::kProved: return "proved";
    case ProofVerdict::kFailed: return "failed";
    case ProofVerdict::kUnproved: return "unproved";
  }
  return "?";
}

std::vector<std::array<Point, 3>> triangulate_ring(const std::vector<Point>& ring) {
  std::vector<std::array<Point, 3>> out;
  for (const std::array<int, 3>& t : triangulate_ring_indices(ring)) out.push_back({ring[t[0]], ring[t[1]], ring[t[2]]});
  return out;
}

std::vector<std::array<int, 3>> triangulate_ring_indices(const std::vector<Point>& ring) {
  std::vector<std::array<int, 3>> out;
  std::vector<int> idx(ring.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::vector<PointD> d;
  d.reserve(ring.size());
  for (const Point& p : ring) d.push_back(to_double(p));
  const auto orient = [&](int a, int b, int c) { return orientation(ring[a], d[a], ring[b], d[b], ring[c], d[c]); };
  // An ear: a convex corner whose triangle holds no other remaining vertex (closed). Where none
  // is convex (only straight corners left on a chain), drop a straight corner (zero area).
  while (idx.size() > 3) {
    const int m = static_cast<int>(idx.size());
    int ear = -1;
    for (int pass = 0; pass < 2 && ear < 0; ++pass)
      for (int i = 0; i < m && ear < 0; ++i) {
        const int a = idx[(i + m - 1) % m], b = idx[i], c = idx[(i + 1) % m];
        const int o = orient(a, b, c);
        if (pass == 0 ? o <= 0 : o != 0) continue;
        bool empty = true;
        for (int k = 0; k < m && empty && o > 0; ++k) {
          if (k == i || k == (i + m - 1) % m || k == (i + 1) % m) continue;
          const int p = idx[k];
          if (orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0) empty = false;
        }
        if (empty) ear = i;
      }
    if (ear < 0) ear = 0;  // not simple: give up on ears (the proof then fails its hull tests)
    const int a = idx[(ear + m - 1) % m], b = idx[ear], c = idx[(ear + 1) % m];
    if (orient(a, b, c) > 0) out.push_back({a, b, c});
    idx.erase(idx.begin() + ear);
  }
  if (idx.size() == 3 && orient(idx[0], idx[1], idx[2]) > 0) out.push_back({idx[0], idx[1], idx[2]});
  return out;
}

namespace {

double dist_d(const PointD& a, const PointD& b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// Exactly whether x lies closer than r to the closed segment [a, b] (squared distance < r^2),
/// settled in floating point where the doubles' distance is clear of r by its error bound: with
/// M the largest magnitude involved, the inputs' rounding moves the distance by less than
/// 3 * 2^-52 M and its evaluation adds less than 25 * 2^-52 M (see roadmap/geodesic.cpp); 64
/// leaves a factor 2.
/// (ad, bd, xd are to_double of a, b, x.)
bool closer_than(const Point& a, const PointD& ad, const Point& b, const PointD& bd, const Point& x, const PointD& xd,
                 double r) {
  const double m = std::max({std::fabs(ad.x), std::fabs(ad.y), std::fabs(bd.x), std::fabs(bd.y), std::fabs(xd.x),
                             std::fabs(xd.y)});
  if (m > 1e-100 && m < 1e100) {
    const double d = distance_to_segment(ad, bd, xd), err = 64 * 0x1p-52 * m;
    if (d > r + err) return false;
    if (d < r - err) return true;
  }
  const Rational rr(r);
  return squared_distance_to_segment(a, b, x) < rr * rr;
}

bool closer_than(const Point& a, const Point& b, const Point& x, double r) {
  return closer_than(a, to_double(a), b, to_double(b), x, to_double(x), r);
}

/// A point common to two closed segments that intersect (exact).
Point common_point(const Point& a, const Point& b, const Point& c, const Point& d) {
  for (const Point* p : {&a, &b})
    if (on_segment(c, d, *p)) return *p;
  for (const Point* p : {&c, &d})
    if (on_segment(a, b, *p)) return *p;
  // A proper crossing: a + t (b - a) with t = ((c - a) x (d - c)) / ((b - a) x (d - c)).
  const Rational ux = b.x - a.x, uy = b.y - a.y, vx = d.x - c.x, vy = d.y - c.y;
  const Rational t = ((c.x - a.x) * vy - (c.y - a.y) * vx) / (ux * vy - uy * vx);
  return Point{a.x + t * ux, a.y + t * uy};
}

/// A point common to two closed polygons, if they meet.
std::optional<Point> rings_meet(const std::vector<Point>& a, const std::vector<Point>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < b.size(); ++k) {
      const Point &p = a[i], &q = a[(i + 1) % a.size()], &r = b[k], &s = b[(k + 1) % b.size()];
      if (segments_intersect(p, q, r, s)) return common_point(p, q, r, s);
    }
  if (locate_in_polygon(b, a[0]) >= 0) return a[0];
  if (locate_in_polygon(a, b[0]) >= 0) return b[0];
  return std::nullopt;
}

/// A point (not copied: it outlives the hull) with its doubles (to_double).
struct PointWithD {
  const Point* p;
  PointD d;
  bool stable = false;  // p stays where it is for the whole proof (not a leaf's scratch point)
  bool operator<(const PointWithD& o) const { return *p < *o.p; }
  bool operator==(const PointWithD& o) const { return *p == *o.p; }
};

/// Convex hull (counter-clockwise, no repeated or collinear points), exact; the doubles ride
/// along for the orientation filter and for the caller. `pts` is reordered; the hull goes to `h`.
void convex_hull(std::vector<PointWithD>& pts, std::vector<PointWithD>& h) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) {
    h = pts;
    return;
  }
  const auto turn = [](const PointWithD& a, const PointWithD& b, const PointWithD& c) {
    return orientation(*a.p, a.d, *b.p, b.d, *c.p, c.d);
  };
  h.resize(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && turn(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
}

/// One triangle of the cover, with its doubles in the cell's frame. Its corners are not copied:
/// they live in the strategy's first triangles or in the prover's list of midpoints.
struct Tri {
  std::array<const Point*, 3> p;
  std::array<PointD, 3> d;  // in the cell's frame
  std::array<PointD, 3> a;  // to_double of each corner
  int depth = 0;
  int pocket = -2;  // inside pocket j (j >= 0), outside every pocket (-1), or not known (-2)
  unsigned checked = 0;  // bit i: corner i was already probed exactly (and is not hidden)
  // Which triangle of the subdivision this is, the same in every proof of the cell: its first
  // triangle, and the halves taken since (a leading 1, then a bit per bisection).
  std::uint32_t root = 0;
  std::uint64_t path = 1;
};

/// The key of a sight check the prover may remember (see CellStrategy::cover_check_passed):
/// triangle t seen whole from the hub (group -1) or from the end of spoke `group`; 0 when the
/// key would not fit (then it is not remembered).
std::uint64_t cover_key(const Tri& t, int group) {
  if (t.root >= (1u << 10) || group + 1 >= (1 << 5) || t.path >= (std::uint64_t{1} << 49)) return 0;
  return t.path | std::uint64_t{t.root} << 49 | std::uint64_t(group + 1) << 59;
}

/// Cuts the pocket `pocket` (corner, then its side of the ray, then the ray's end, or corner,
/// end, then its side) off the ring `rest` along its ray. False when it is not a side of it.
bool cut_pocket(std::vector<Point>& rest, const std::vector<Point>& pocket, const Point& corner, const Point& end) {
  const auto find = [&rest](const Point& p) {
    return static_cast<int>(std::find(rest.begin(), rest.end(), p) - rest.begin());
  };
  if (find(end) == static_cast<int>(rest.size())) {
    bool placed = false;
    for (std::size_t i = 0; i < rest.size() && !placed; ++i)
      if (on_segment(rest[i], rest[(i + 1) % rest.size()], end)) {
        rest.insert(rest.begin() + static_cast<long>(i) + 1, end);
        placed = true;
      }
    if (!placed) return false;
  }
  const int m = static_cast<int>(rest.size()), c = find(corner), e = find(end);
  if (c == m || e == m || c == e) return false;
  std::vector<Point> forward, backward;  // rest's vertices strictly between corner and end, each way
  for (int i = (c + 1) % m; i != e; i = (i + 1) % m) forward.push_back(rest[i]);
  for (int i = (e + 1) % m; i != c; i = (i + 1) % m) backward.push_back(rest[i]);
  const int q = static_cast<int>(pocket.size());
  std::vector<Point> drop;
  if (q >= 3 && pocket[0] == corner && pocket[q - 1] == end &&
      std::equal(pocket.begin() + 1, pocket.end() - 1, forward.begin(), forward.end()))
    drop = forward;
  else if (q >= 3 && pocket[0] == corner && pocket[1] == end &&
           std::equal(pocket.begin() + 2, pocket.end(), backward.begin(), backward.end()))
    drop = backward;
  else
    return false;
  std::vector<Point> kept;
  for (Point& p : rest)
    if (std::find(drop.begin(), drop.end(), p) == drop.end()) kept.push_back(std::move(p));
  rest = std::move(kept);
  return rest.size() >= 3;
}

/// Is x (double) inside the closed triangle, by floating-point orientation (approximate).
bool inside_tri_d(const std::array<PointD, 3>& t, const PointD& x) {
  auto o = [](const PointD& a, const PointD& b, const PointD& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  return o(t[0], t[1], x) >= 0 && o(t[1], t[2], x) >= 0 && o(t[2], t[0], x) >= 0;
}

/// Floating-point distance between two closed segments (approximate; the caller adds margins).
double segment_segment_d(const PointD& a, const PointD& b, const PointD& c, const PointD& d) {
  auto o = [](const PointD& p, const PointD& q, const PointD& r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  const double o1 = o(a, b, c), o2 = o(a, b, d), o3 = o(c, d, a), o4 = o(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return 0;
  return std::min({distance_to_segment(c, d, a), distance_to_segment(c, d, b), distance_to_segment(a, b, c),
                   distance_to_segment(a, b, d)});
}

/// What the proof knows of one spoke: its shadow ray, zone and pocket, in the cell's frame.
struct SpokeData {
  PointD c, e;          // the ray's corner and end
  PointD corner_a, end_a;  // to_double of them (absolute)
  double len = 0;       // the ray's length
  bool short_ray = false;  // under 1e-4 of the cell's scale: distances bounded through the corner
  double r = 0;         // the zone's radius
  double L = 0;         // the spoke's length (doubles: the arc lengths)
  double bound = 0;     // d_j / r_j with the exact d_j, rounded up
  Point end;            // b_j
  PointD end_d;         // to_double(b_j)
  BoxD pocket_box{0, 0, -1, -1};
  bool has_pocket = false;
  std::vector<PointD> pocket_d;  // the pocket's vertices in the cell's frame
  /// The distance from x (the cell's frame) to the ray; to its corner for a short ray.
  double distance(const PointD& x) const { return short_ray ? dist_d(x, c) : distance_to_segment(c, e, x); }
};

/// What a cell's proofs share whatever the radii (Prover::radius_free).
struct RadiusFree {
  Point origin;   // the frame's origin, the ring's first vertex
  double eta = 0; // margin on every floating-point distance
  std::optional<std::pair<Point, Point>> roadmap_fault;  // where the roadmap leaves the cell
  std::vector<SpokeData> spokes;  // all but r and bound
  std::optional<std::pair<Point, Point>> pockets_meet;  // a point where two pockets meet
  std::vector<Rational> pair_distances;  // squared distance of rays a < b, pair by pair
};

struct PairHash {
  std::size_t operator()(const std::pair<const Point*, const Point*>& k) const {
    return std::hash<const void*>()(k.first) * 31 + std::hash<const void*>()(k.second);
  }
};

/// A point of a guard set (not copied) with its doubles (to_double).
struct GuardPoint {
  const Point* p = nullptr;  // null: not built yet (Prover::materialize)
  PointD d;
  bool stable = true;  // false for a leaf's scratch point (a stretch end)
};

/// One group of a leaf's guard set: a single point, or the two ends of a straight stretch.
struct GuardGroup {
  std::array<GuardPoint, 2> p;
  int size = 0;
  // A straight stretch of leg `leg` of spoke `spoke` between arc lengths u0 <= u1 (leg -1: not one).
  int spoke = -1, leg = -1;
  double u0 = 0, u1 = 0;
  static GuardGroup one(const GuardPoint& a) { return {{a, a}, 1}; }
  static GuardGroup two(const GuardPoint& a, const GuardPoint& b) { return {{a, b}, 2}; }
};

class Prover {
 public:
  Prover(const CellStrategy& s, const ProofOptions& o) : s_(s), o_(o), cell_(s.cell()) {}

  CellProof run() {
    if (cell_.kind == GuardKind::kStatic) return prove_static();
    if (!premises()) return out_;
    cover();
    return out_;
  }

 private:
  const CellStrategy& s_;
  const ProofOptions& o_;
  const GuardCell& cell_;
  CellProof out_;
  Point origin_;
  double eta_ = 0;  // margin on every floating-point distance
  std::vector<SpokeData> spokes_;
  std::vector<std::pair<int, int>> overlapping_;  // zone pairs that may meet outside the pockets
  std::vector<PointWithD> hull_in_, hull_;  // scratch for the hulls of cover()
  std::deque<Point> midpoints_;  // the corners split() makes (a deque: they do not move)
  std::deque<Point> stretch_;    // the stretch ends of the current leaf, reused leaf after leaf
  std::size_t stretch_used_ = 0;
  PointD hub_d_;                 // to_double of the hub
  // Hull sides between points that stay put (triangle corners, the hub, spoke ends and bends)
  // tested in this proof: neighbouring triangles share them. Keyed by the two addresses.
  std::unordered_map<std::pair<const Point*, const Point*>, bool, PairHash> sides_;

  /// Exact: the closed segment ab lies in the cell (remembered for sides between stable points).
  bool side_inside(const PointWithD& a, const PointWithD& b) {
    if (!a.stable || !b.stable) return s_.ring().contains_segment(*a.p, a.d, *b.p, b.d);
    const auto key = a.p < b.p ? std::make_pair(a.p, b.p) : std::make_pair(b.p, a.p);
    const auto found = sides_.find(key);
    if (found != sides_.end()) return found->second;
    const bool in = s_.ring().contains_segment(*a.p, a.d, *b.p, b.d);
    sides_.emplace(key, in);
    return in;
  }

  static Point centroid(const Tri& t) {
    Point c;
    mean3(c.x, t.p[0]->x, t.p[1]->x, t.p[2]->x);
    mean3(c.y, t.p[0]->y, t.p[1]->y, t.p[2]->y);
    return c;
  }

  PointD frame(const Point& p) const { return frame_double(p, origin_); }

  /// Spoke j's end b_j, the guard of its pocket, as a group of one.
  GuardGroup end_of(int j) const { return GuardGroup::one({&spokes_[j].end, spokes_[j].end_d}); }

  CellProof& fail(const std::string& reason, const Point& x, const Point& g) {
    out_.verdict = ProofVerdict::kFailed;
    out_.reason = reason;
    out_.counterexample = x;
    out_.counterexample_guard = g;
    return out_;
  }

  CellProof prove_static() {
    // A point sees all of a simple polygon exactly when it lies on the inner side of (or on)
    // every edge's line (the kernel). Where it lies strictly outside one edge's line, the
    // midpoint of that edge is hidden from it: the line of sight reaches it from outside.
    const std::vector<Point>& ring = cell_.ring;
    out_.subcells = 1;
    out_.tested = 1;
    for (std::size_t e = 0; e < ring.size(); ++e) {
      const Point &a = ring[e], &b = ring[(e + 1) % ring.size()];
      if (orientation(a, b, cell_.position) < 0)
        return fail("visibility", Point{(a.x + b.x) / 2, (a.y + b.y) / 2}, cell_.position);
    }
    out_.verdict = ProofVerdict::kProved;
    return out_;
  }

  /// What premises() needs that does not depend on the radii: computed once per cell, shared by
  /// its proofs at other radii (a zone search proves one cell a dozen times).
  static RadiusFree radius_free(const CellStrategy& s) {
    RadiusFree f;
    const GuardCell& cell = s.cell();
    const std::vector<Point>& ring = cell.ring;
    f.origin = ring[0];
    const auto frame = [&f](const Point& p) { return frame_double(p, f.origin); };
    double extent = 0, magnitude = 0;
    for (const Point& p : ring) {
      const PointD fr = frame(p), a = to_double(p);
      extent = std::max({extent, std::fabs(fr.x), std::fabs(fr.y)});
      magnitude = std::max({magnitude, std::fabs(a.x), std::fabs(a.y)});
    }
    // The map evaluates distances in absolute doubles; both its rounding and ours stay far
    // below 1e-9 of the largest coordinate for rays longer than 1e-4 of the cell (shorter rays
    // are bounded through their corner, below).
    f.eta = 2e-9 * std::max(extent, magnitude);
    const Roadmap& rm = cell.roadmap;
    const int k = static_cast<int>(rm.spokes.size());
    if (s.ring().locate(rm.hub) < 0) {
      f.roadmap_fault = {rm.hub, rm.hub};
    } else {
      for (const Spoke& sp : rm.spokes) {
        for (std::size_t i = 1; i < sp.path.points.size() && !f.roadmap_fault; ++i) {
          const Point &a = sp.path.points[i - 1], &b = sp.path.points[i];
          if (!s.ring().contains_segment(a, to_double(a), b, to_double(b))) f.roadmap_fault = {b, a};
        }
        if (f.roadmap_fault) break;
      }
    }
    if (f.roadmap_fault) return f;
    for (int j = 0; j < k; ++j) {
      const Shadow& sh = s.shadows()[j];
      SpokeData d;
      d.c = frame(sh.corner);
      d.e = frame(sh.end);
      d.corner_a = to_double(sh.corner);
      d.end_a = to_double(sh.end);
      d.len = dist_d(d.c, d.e);
      d.short_ray = d.len < 1e-4 * std::max(extent, magnitude);
      d.L = s.spoke_length(j);
      d.end = rm.spokes[j].path.points.back();
      d.end_d = to_double(d.end);
      if (!s.pocket(j).empty()) {
        d.has_pocket = true;
        d.pocket_box = {1e300, 1e300, -1e300, -1e300};
        for (const Point& p : sh.pocket) {
          const PointD fr = frame(p);
          d.pocket_d.push_back(fr);
          d.pocket_box = {std::min(d.pocket_box.x0, fr.x), std::min(d.pocket_box.y0, fr.y),
                          std::max(d.pocket_box.x1, fr.x), std::max(d.pocket_box.y1, fr.y)};
        }
      }
      f.spokes.push_back(std::move(d));
    }
    // Continuity. Pockets map to their spoke ends: two pockets that meet make g jump there.
    for (int a = 0; a < k && !f.pockets_meet; ++a)
      for (int b = a + 1; b < k && !f.pockets_meet; ++b)
        if (f.spokes[a].has_pocket && f.spokes[b].has_pocket)
          if (auto p = rings_meet(s.shadows()[a].pocket, s.shadows()[b].pocket)) f.pockets_meet = {*p, f.spokes[a].end};
    for (int a = 0; a < k; ++a)
      for (int b = a + 1; b < k; ++b) {
        const Shadow &sa = s.shadows()[a], &sb = s.shadows()[b];
        Rational d2;
        if (segments_intersect(sa.corner, sa.end, sb.corner, sb.end)) {
          d2 = 0;
        } else {
          d2 = std::min({squared_distance_to_segment(sb.corner, sb.end, sa.corner),
                         squared_distance_to_segment(sb.corner, sb.end, sa.end),
                         squared_distance_to_segment(sa.corner, sa.end, sb.corner),
                         squared_distance_to_segment(sa.corner, sa.end, sb.end)});
        }
        f.pair_distances.push_back(std::move(d2));
      }
    return f;
  }

  /// Radii, roadmap, speed, pockets and zone overlaps. False when the proof ends here.
  bool premises() {
    const RadiusFree& f = s_.radius_free_cache<RadiusFree>([this] { return radius_free(s_); });
    origin_ = f.origin;
    eta_ = f.eta;
    const Roadmap& rm = cell_.roadmap;
    hub_d_ = to_double(rm.hub);
    const int k = static_cast<int>(rm.spokes.size());
    if (static_cast<int>(cell_.radii.size()) != k) {
      out_.verdict = ProofVerdict::kFailed;
      out_.reason = "radius";
      return false;
    }
    if (f.roadmap_fault) {
      fail("roadmap", f.roadmap_fault->first, f.roadmap_fault->second);
      return false;
    }
    for (int j = 0; j < k; ++j) {
      SpokeData d = f.spokes[j];
      d.r = cell_.radii[j];
      if (!(d.r > 0) || !std::isfinite(d.r)) {
        fail("radius", s_.shadows()[j].corner, d.end);
        return false;
      }
      // The exact spoke length, rounded up: the speed bound below has no slack.
      d.bound = s_.spoke_ratio_bound(j, d.r);
      out_.lipschitz = std::max(out_.lipschitz, d.bound);
      spokes_.push_back(std::move(d));
    }
    // Speed: in zone j the guard's arc length is d_j (1 - delta / r_j), and delta is
    // 1-Lipschitz, so the map moves at most d_j / r_j times as fast as the intruder; d_j / r_j is
    // bounded above in doubles from the exact d_j, and must not exceed the claim.
    if (out_.lipschitz > cell_.speed_ratio) {
      int worst = 0;
      for (int j = 0; j < k; ++j)
        if (spokes_[j].bound > spokes_[worst].bound) worst = j;
      fail("speed", s_.shadows()[worst].corner, spokes_[worst].end);
      return false;
    }
    if (f.pockets_meet) {
      fail("jump", f.pockets_meet->first, f.pockets_meet->second);
      return false;
    }
    // Two zones within r_j + r_k of each other have a tie line where g jumps between spokes,
    // unless the overlap lies outside the cell or in pockets: exactly separated pairs are
    // done; the others are settled triangle by triangle.
    std::size_t pair = 0;
    for (int a = 0; a < k; ++a)
      for (int b = a + 1; b < k; ++b) {
        const Rational& d2 = f.pair_distances[pair++];
        const Rational reach = Rational(spokes_[a].r) + Rational(spokes_[b].r);
        const bool overlapping = d2 < reach * reach;
        if (overlapping) overlapping_.emplace_back(a, b);
        if (o_.keep_certificate) out_.zone_pairs.push_back({a, b, d2, overlapping});
      }
    return true;
  }

  /// Whether x is closer to zone a than to zone b, relatively: (delta_a - r_a) - (delta_b - r_b),
  /// negative in zone a and outside zone b, positive the other way round.
  double zone_balance(const PointD& x, int a, int b) const {
    return (spokes_[a].distance(x) - spokes_[a].r) - (spokes_[b].distance(x) - spokes_[b].r);
  }

  /// Floating-point distance from the convex polygon `poly` (counter-clockwise, 3 or 4
  /// vertices) to ray j; 0 where they meet.
  double polygon_ray_distance(const std::array<PointD, 4>& poly, int m, int j) const {
    const SpokeData& d = spokes_[j];
    const PointD& c = d.c;
    const PointD e = d.short_ray ? d.c : d.e;
    bool inside = true;
    double best = 1e300;
    for (int i = 0; i < m; ++i) {
      const PointD &u = poly[i], &v = poly[(i + 1) % m];
      inside = inside && (v.x - u.x) * (c.y - u.y) - (v.y - u.y) * (c.x - u.x) >= 0;
      best = std::min(best, segment_segment_d(u, v, c, e));
    }
    return inside ? 0 : best;
  }

  /// A line that splits t into a part clear of zone a and a part clear of zone b (both reach t,
  /// their rays are closer than r_a + r_b): where the balance of the two zones changes sign on
  /// two sides of t, the chord between those points, if the part on each side lies, in
  /// floating point and by the proof's margin, at least r from the other zone's ray. Only a
  /// leaf may use it, and only to be a leaf where the subdivision would go on: the certificate
  /// records the line, and the checker clips the triangle by it exactly.
  bool separation(const Tri& t, int a, int b, ZoneSeparation* out) const {
    double g[3];
    for (int i = 0; i < 3; ++i) g[i] = zone_balance(t.d[i], a, b);
    int lone = -1;  // the corner whose balance has the other sign
    for (int i = 0; i < 3 && lone < 0; ++i)
      if ((g[i] < 0) != (g[(i + 1) % 3] < 0) && (g[i] < 0) != (g[(i + 2) % 3] < 0)) lone = i;
    if (lone < 0) return false;
    const int before = (lone + 2) % 3, after = (lone + 1) % 3;
    // Where the balance changes sign on the sides (before, lone) and (lone, after), by bisection.
    const auto crossing = [&](int from, int to) {
      double lo = 0, hi = 1;
      const bool negative_at_lo = g[from] < 0;
      const PointD &u = t.d[from], &v = t.d[to];
      for (int k = 0; k < 40; ++k) {
        const double mid = (lo + hi) / 2;
        const PointD x{u.x + mid * (v.x - u.x), u.y + mid * (v.y - u.y)};
        ((zone_balance(x, a, b) < 0) == negative_at_lo ? lo : hi) = mid;
      }
      return (lo + hi) / 2;
    };
    const double t1 = crossing(before, lone), t2 = crossing(lone, after);
    if (!(t1 > 0 && t1 < 1 && t2 > 0 && t2 < 1)) return false;
    const auto along = [&t](int from, int to, double f) {
      return PointD{t.d[from].x + f * (t.d[to].x - t.d[from].x), t.d[from].y + f * (t.d[to].y - t.d[from].y)};
    };
    const PointD p = along(before, lone, t1), q = along(lone, after, t2);
    // The corner's part [p, lone, q] and the rest [q, after, before, p], counter-clockwise.
    const std::array<PointD, 4> corner_part{p, t.d[lone], q, q}, rest{q, t.d[after], t.d[before], p};
    // The corner's part must be clear of the zone its corner is not in (balance < 0: in a's side).
    const int clear_of_corner = g[lone] < 0 ? b : a, clear_of_rest = g[lone] < 0 ? a : b;
    const auto margin = [this](int j) { return spokes_[j].short_ray ? spokes_[j].len + 2 * eta_ : 2 * eta_; };
    if (polygon_ray_distance(corner_part, 3, clear_of_corner) < spokes_[clear_of_corner].r + margin(clear_of_corner))
      return false;
    if (polygon_ray_distance(rest, 4, clear_of_rest) < spokes_[clear_of_rest].r + margin(clear_of_rest)) return false;
    if (out) {
      // The line's exact points: at the same fractions of the exact sides. Left of p -> q lies
      // the rest, right of it the corner's part.
      const auto exact_along = [&t](int from, int to, double f) {
        const Rational ff(f);
        const Point &u = *t.p[from], &v = *t.p[to];
        return Point{u.x + ff * (v.x - u.x), u.y + ff * (v.y - u.y)};
      };
      const Point pe = exact_along(before, lone, t1), qe = exact_along(lone, after, t2);
      // The record's left side is clear of zone `a` of the record.
      if (clear_of_rest == a) *out = {a, b, pe, qe};
      else *out = {a, b, qe, pe};
    }
    return true;
  }

  /// [lo, hi] bounds on the distance from points of t to ray j (margins included).
  std::pair<double, double> distance_range(const Tri& t, const SpokeData& d) const {
    const bool point = d.short_ray;
    const double margin = point ? d.len + eta_ : eta_;
    double hi = 0;
    for (const PointD& v : t.d) hi = std::max(hi, d.distance(v));
    double lo;
    if (inside_tri_d(t.d, d.c) || (!point && inside_tri_d(t.d, d.e))) {
      lo = 0;
    } else {
      lo = 1e300;
      for (int i = 0; i < 3; ++i) {
        const PointD &a = t.d[i], &b = t.d[(i + 1) % 3];
        lo = std::min(lo, point ? distance_to_segment(a, b, d.c) : segment_segment_d(a, b, d.c, d.e));
      }
    }
    return {std::max(0.0, lo - margin), hi + margin};
  }

  /// Exact: is p (pd in the cell's frame) in the closed triangle t?
  static bool in_tri(const Tri& t, const Point& p, const PointD& pd) {
    return orientation(*t.p[0], t.d[0], *t.p[1], t.d[1], p, pd) >= 0 &&
           orientation(*t.p[1], t.d[1], *t.p[2], t.d[2], p, pd) >= 0 &&
           orientation(*t.p[2], t.d[2], *t.p[0], t.d[0], p, pd) >= 0;
  }

  /// Exact: is every point of t at distance >= r_j from ray j? (Decides the cases the
  /// floating-point range leaves open, so that a zone that only touches a corner is settled.)
  bool exactly_outside_zone(const Tri& t, int j) const {
    const Shadow& sh = s_.shadows()[j];
    const SpokeData& d = spokes_[j];
    const double r = d.r;
    if (in_tri(t, sh.corner, d.c) || in_tri(t, sh.end, d.e)) return false;
    for (int e = 0; e < 3; ++e) {
      const int f = (e + 1) % 3;
      const Point &a = *t.p[e], &b = *t.p[f];
      if (segments_intersect(a, t.d[e], b, t.d[f], sh.corner, d.c, sh.end, d.e)) return false;
      const PointD &ad = t.a[e], &bd = t.a[f];
      if (closer_than(sh.corner, d.corner_a, sh.end, d.end_a, a, ad, r)) return false;
      if (closer_than(a, ad, b, bd, sh.corner, d.corner_a, r) || closer_than(a, ad, b, bd, sh.end, d.end_a, r))
        return false;
    }
    return true;
  }

  bool box_meets(const BoxD& b, const Tri& t) const {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const PointD& v : t.d) {
      x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
    }
    return !(x1 + eta_ < b.x0 || b.x1 + eta_ < x0 || y1 + eta_ < b.y0 || b.y1 + eta_ < y0);
  }

  /// Exact: is the triangle inside pocket j; does it meet it.
  std::pair<bool, bool> pocket_relation(const Tri& t, int j) const {
    const FilteredRing& pk = s_.pocket(j);
    int in = 0;
    for (int i = 0; i < 3; ++i) in += pk.locate(*t.p[i], t.a[i]) >= 0;
    if (in == 3) {
      bool all = true;
      for (int i = 0; i < 3 && all; ++i)
        all = pk.contains_segment(*t.p[i], t.a[i], *t.p[(i + 1) % 3], t.a[(i + 1) % 3]);
      if (all) return {true, true};
    }
    if (in > 0) return {false, true};
    const std::vector<Point>& ring = pk.points();
    const std::vector<PointD>& rd = spokes_[j].pocket_d;
    for (std::size_t i = 0; i < ring.size(); ++i)
      if (in_tri(t, ring[i], rd[i])) return {false, true};
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const std::size_t i1 = (i + 1) % ring.size();
      for (int e = 0; e < 3; ++e) {
        const int f = (e + 1) % 3;
        if (segments_intersect(ring[i], rd[i], ring[i1], rd[i1], *t.p[e], t.d[e], *t.p[f], t.d[f])) return {false, true};
      }
    }
    return {false, false};
  }

  /// Spoke j between arc lengths a0 <= a1, as one straight piece per leg of its path (a piece
  /// that bent round a corner would have a hull cutting that corner).
  void spoke_stretch(int j, double a0, double a1, std::vector<GuardGroup>& out, std::vector<GuardSetTag>& tags) {
    const std::vector<double>& cum = s_.spoke_arc_lengths(j);
    const std::vector<Point>& pts = cell_.roadmap.spokes[j].path.points;
    if (cum.size() < 2) {
      out.push_back(GuardGroup::one(stretch_point(j, a0)));
      tags.push_back({GuardSetTag::kStretch, j, 0});
      return;
    }
    for (std::size_t i = 1; i < cum.size(); ++i) {
      if (cum[i] < a0 && i + 1 < cum.size()) continue;
      // An end inside the leg is built only if its sight check is not already known (materialize).
      const GuardPoint from = cum[i - 1] >= a0 ? GuardPoint{&pts[i - 1], to_double(pts[i - 1])} : GuardPoint{};
      const bool last = cum[i] >= a1 || i + 1 == cum.size();
      const GuardPoint to = last ? GuardPoint{} : GuardPoint{&pts[i], to_double(pts[i])};
      GuardGroup group = GuardGroup::two(from, to);
      // Its ends are the leg's points at these arc lengths (CellStrategy::point_at on leg i).
      group.spoke = j;
      group.leg = static_cast<int>(i) - 1;
      group.u0 = std::max(a0, cum[i - 1]);
      group.u1 = last ? a1 : cum[i];
      out.push_back(group);
      tags.push_back({GuardSetTag::kStretch, j, static_cast<int>(i) - 1});
      if (last) break;
    }
  }

  /// Builds the ends of a stretch that spoke_stretch left to build (at its arc lengths u0, u1).
  void materialize(GuardGroup& group) {
    if (group.size == 2 && !group.p[0].p) group.p[0] = stretch_point(group.spoke, group.u0);
    if (group.size == 2 && !group.p[1].p) group.p[1] = stretch_point(group.spoke, group.u1);
  }

  /// The exact point at arc length a of spoke j, in this leaf's scratch.
  GuardPoint stretch_point(int j, double a) {
    if (stretch_used_ == stretch_.size()) stretch_.emplace_back();
    Point& p = stretch_[stretch_used_++];
    s_.point_at({j, a}, p);
    return {&p, to_double(p), false};
  }

  /// Exact check of one intruder position; true (and the proof failed) when it is hidden.
  bool hidden(const Point& x, const PointD& xd) {
    if (!guard_misses(s_, x, xd)) return false;
    fail("visibility", x, s_.point_at(s_.position_of(x)));
    return true;
  }

  /// Exact: x in the cell, outside every pocket, strictly inside zones a and b.
  bool tie_witness(const Point& x, const PointD& xd, int a, int b) {
    if (s_.ring().locate(x, xd) < 0) return false;
    for (std::size_t j = 0; j < spokes_.size(); ++j)
      if (spokes_[j].has_pocket && s_.pocket(static_cast<int>(j)).locate(x, xd) >= 0) return false;
    for (int j : {a, b}) {
      const Shadow& sh = s_.shadows()[j];
      const SpokeData& d = spokes_[j];
      if (!closer_than(sh.corner, d.corner_a, sh.end, d.end_a, x, xd, d.r)) return false;
    }
    out_.verdict = ProofVerdict::kFailed;
    out_.reason = "jump";
    out_.counterexample = x;
    out_.counterexample_guard = s_.point_at({b, spokes_[b].L});
    return true;
  }

  void split(const Tri& t, std::deque<Tri>& queue) {
    int e = 0;
    double best = -1;
    for (int i = 0; i < 3; ++i) {
      const double l = dist_d(t.d[i], t.d[(i + 1) % 3]);
      if (l > best) best = l, e = i;
    }
    const int a = e, b = (e + 1) % 3, c = (e + 2) % 3;
    midpoints_.emplace_back();
    Point& mp = midpoints_.back();
    midpoint(mp.x, t.p[a]->x, t.p[b]->x);
    midpoint(mp.y, t.p[a]->y, t.p[b]->y);
    const Point* m = &mp;
    const PointD md{(t.d[a].x + t.d[b].x) / 2, (t.d[a].y + t.d[b].y) / 2};
    const PointD ma = to_double(mp);
    const auto bit = [&t](int i, int to) { return ((t.checked >> i) & 1u) << to; };
    queue.push_back(Tri{{t.p[a], m, t.p[c]}, {t.d[a], md, t.d[c]}, {t.a[a], ma, t.a[c]}, t.depth + 1, t.pocket,
                        bit(a, 0) | bit(c, 2), t.root, t.path << 1});
    queue.push_back(Tri{{m, t.p[b], t.p[c]}, {md, t.d[b], t.d[c]}, {ma, t.a[b], t.a[c]}, t.depth + 1, t.pocket,
                        bit(b, 1) | bit(c, 2), t.root, t.path << 1 | 1});
  }

  /// The first triangles: the pockets' and the rest's, each triangulated on its own, so that
  /// no triangle straddles a ray (else the whole cell, and pocket tests per triangle).
  /// (They depend on the ring and pockets only: built once per cell, kept with its strategy.)
  std::deque<Tri> first_triangles() const {
    const auto make = [this] {
      std::vector<CellStrategy::CoverTriangle> out;
      const auto add = [&](const std::vector<Point>& ring, int pocket) {
        const std::vector<std::array<int, 3>> tris = triangulate_ring_indices(ring);
        std::vector<PointD> f(ring.size()), a(ring.size());
        std::vector<char> framed(ring.size(), 0);  // each vertex converted once, as it is used
        for (const std::array<int, 3>& t : tris)
          for (int v : t)
            if (!framed[v]) f[v] = frame(ring[v]), a[v] = to_double(ring[v]), framed[v] = 1;
        for (const std::array<int, 3>& t : tris)
          out.push_back({{ring[t[0]], ring[t[1]], ring[t[2]]}, {f[t[0]], f[t[1]], f[t[2]]}, {a[t[0]], a[t[1]], a[t[2]]},
                         pocket});
      };
      std::vector<Point> rest = cell_.ring;
      bool cut = true;
      for (std::size_t j = 0; j < spokes_.size() && cut; ++j)
        if (spokes_[j].has_pocket)
          cut = cut_pocket(rest, s_.shadows()[j].pocket, s_.shadows()[j].corner, s_.shadows()[j].end);
      if (!cut) {
        add(cell_.ring, -2);
        return out;
      }
      add(rest, -1);
      for (std::size_t j = 0; j < spokes_.size(); ++j)
        if (spokes_[j].has_pocket) add(s_.shadows()[j].pocket, static_cast<int>(j));
      return out;
    };
    std::deque<Tri> queue;
    const std::vector<CellStrategy::CoverTriangle>& first = s_.cover_triangles(make);
    for (std::size_t i = 0; i < first.size(); ++i)
      queue.push_back(Tri{{&first[i].p[0], &first[i].p[1], &first[i].p[2]}, first[i].d, first[i].a, 0, first[i].pocket, 0,
                          static_cast<std::uint32_t>(i), 1});
    return queue;
  }

  void cover() {
    std::deque<Tri> queue = first_triangles();
    const int k = static_cast<int>(spokes_.size());
    std::vector<GuardGroup> guard;    // groups: straight stretches of spokes, single points
    std::vector<int> kinds;
    std::vector<GuardSetTag> tags;    // per group, for the certificate
    std::vector<LeafZone> zones;      // per zone that may reach the leaf, for the certificate
    std::vector<ZoneSeparation> separations;  // per pair of overlapping zones reaching it (certificate)
    std::vector<std::pair<double, double>> range(k);
    while (!queue.empty()) {
      check_stop();
      Tri t = std::move(queue.front());
      queue.pop_front();
      if (++out_.tested > o_.max_subcells || t.depth > o_.max_depth) {
        out_.verdict = ProofVerdict::kUnproved;
        out_.reason = "limit";
        return;
      }
      out_.depth = std::max(out_.depth, t.depth);
      guard.clear();
      stretch_used_ = 0;
      kinds.clear();  // per group: -1 the hub, j >= 0 spoke j's end, -2 a stretch of a spoke
      tags.clear();
      zones.clear();
      std::string region;  // what decided the guard set (for the certificate only)
      int inside_pocket = t.pocket >= 0 ? t.pocket : -1;
      if (inside_pocket >= 0) {
        guard.assign(1, end_of(inside_pocket));
        kinds.assign(1, inside_pocket);
        tags.assign(1, {GuardSetTag::kSpokeEnd, inside_pocket, -1});
        if (o_.keep_certificate) region = "pocket " + std::to_string(inside_pocket);
      }
      for (int j = 0; j < k && inside_pocket < 0 && t.pocket == -2; ++j) {
        if (!spokes_[j].has_pocket || !box_meets(spokes_[j].pocket_box, t)) continue;
        const auto [in, meets] = pocket_relation(t, j);
        if (in) {
          inside_pocket = j;
          guard.assign(1, end_of(j));
          kinds.assign(1, j);
          tags.assign(1, {GuardSetTag::kSpokeEnd, j, -1});
          if (o_.keep_certificate) region = "pocket " + std::to_string(j);
        } else if (meets) {
          guard.push_back(end_of(j));
          kinds.push_back(j);
          tags.push_back({GuardSetTag::kSpokeEnd, j, -1});
          if (o_.keep_certificate) region += (region.empty() ? "" : " + ") + std::string("pocket ") + std::to_string(j);
        }
      }
      bool ambiguous = false;
      if (inside_pocket < 0) {
        bool in_some_zone = false, within_one_zone = false;
        std::vector<bool> active(k, false);
        for (int j = 0; j < k; ++j) {
          range[j] = distance_range(t, spokes_[j]);
          const SpokeData& d = spokes_[j];
          if (range[j].first >= d.r) continue;
          if (range[j].first + 2 * eta_ + (d.short_ray ? d.len : 0) >= d.r &&
              exactly_outside_zone(t, j))
            continue;
          active[j] = true;
          in_some_zone = true;
          if (range[j].second < d.r) within_one_zone = true;
          // Arc lengths d_j (1 - delta / r_j) over the range, widened for the map's rounding.
          const double t0 = range[j].first / d.r, t1 = std::min(1.0, range[j].second / d.r);
          const double a0 = std::max(0.0, d.L * (1 - t1) - 1e-9 * d.L), a1 = std::min(d.L, d.L * (1 - t0) + 1e-9 * d.L);
          spoke_stretch(j, a0, a1, guard, tags);
          kinds.resize(guard.size(), -2);
          if (o_.keep_certificate) {
            region += (region.empty() ? "" : " + ") + std::string("zone ") + std::to_string(j);
            zones.push_back({j, range[j].first, range[j].second, a0, a1});
          }
        }
        if (!in_some_zone) {
          guard.push_back(GuardGroup::one({&cell_.roadmap.hub, hub_d_}));
          kinds.push_back(-1);
          tags.push_back({GuardSetTag::kHub, -1, -1});
          if (o_.keep_certificate) region += (region.empty() ? "" : " + ") + std::string("hub");
        } else if (!within_one_zone) {
          guard.push_back(GuardGroup::one({&cell_.roadmap.hub, hub_d_}));
          kinds.push_back(-1);
          tags.push_back({GuardSetTag::kHub, -1, -1});
        }
        for (const auto& [a, b] : overlapping_)
          if (active[a] && active[b]) ambiguous = true;
        if (ambiguous) {
          const Point x = centroid(t);
          const PointD xd = to_double(x);
          for (const auto& [a, b] : overlapping_)
            if (active[a] && active[b] && tie_witness(x, xd, a, b)) return;
          // Both zones of a pair reach t: a leaf only if a line splits t into parts clear of
          // one zone each (no point of t is in both: the map cannot jump in t) and t sees its
          // guard sets. Else subdivided as before, without probing t: a triangle that passes
          // here has no hidden point and no jump, so the first failure in the subdivision's
          // order, and the counterexample, are those of subdividing it.
          separations.clear();
          bool separated = o_.separate_zones;
          for (const auto& [a, b] : overlapping_)
            if (separated && active[a] && active[b]) {
              ZoneSeparation z;
              separated = separation(t, a, b, o_.keep_certificate ? &z : nullptr);
              if (separated && o_.keep_certificate) separations.push_back(std::move(z));
            }
          if (!separated) {
            split(t, queue);
            continue;
          }
        }
      }
      // For each group of the guard set, the hull of the triangle and the group, side by side
      // inside the cell.
      bool ok = true;
      for (std::size_t g = 0; g < guard.size() && ok; ++g) {
        const std::uint64_t key = kinds[g] >= -1 ? cover_key(t, kinds[g]) : 0;
        if (key && s_.cover_check_passed(key)) continue;  // passed in a proof at other radii
        GuardGroup& group = guard[g];
        const std::uint64_t stretch_key = group.leg >= 0 ? cover_key(t, group.spoke) : 0;
        if (stretch_key && s_.stretch_check_passed(stretch_key, group.leg, group.u0, group.u1)) continue;
        materialize(group);
        hull_in_.clear();
        for (int q = 0; q < guard[g].size; ++q)
          hull_in_.push_back({guard[g].p[q].p, guard[g].p[q].d, guard[g].p[q].stable});
        for (int e = 0; e < 3; ++e) hull_in_.push_back({t.p[e], t.a[e], true});
        convex_hull(hull_in_, hull_);
        for (std::size_t i = 0; i < hull_.size() && ok; ++i) {
          const PointWithD &a = hull_[i], &b = hull_[(i + 1) % hull_.size()];
          bool own = false;  // a side of the triangle itself: inside the cell by construction
          for (int e = 0; e < 3 && !own; ++e) own = (*a.p == *t.p[e] && *b.p == *t.p[(e + 1) % 3]);
          if (!own) ok = side_inside(a, b);
        }
        if (ok && key) s_.note_cover_check_passed(key);
        if (ok && stretch_key) s_.note_stretch_check_passed(stretch_key, group.leg, group.u0, group.u1);
      }
      if (!ok && ambiguous) {  // separated zones, but t does not see its guard sets: as before
        split(t, queue);
        continue;
      }
      if (ok) {
        ++out_.subcells;
        if (o_.keep_certificate) {
          ProofSubcell leaf;
          leaf.triangle = {*t.p[0], *t.p[1], *t.p[2]};
          for (GuardGroup& group : guard) {
            materialize(group);
            leaf.guard.emplace_back();
            for (int q = 0; q < group.size; ++q) leaf.guard.back().push_back(*group.p[q].p);
          }
          leaf.tags = tags;
          leaf.region = region;
          leaf.zones = zones;
          if (ambiguous) leaf.separations = std::move(separations);
          out_.certificate.push_back(std::move(leaf));
        }
        continue;
      }
      const Point centre = centroid(t);
      if (hidden(centre, to_double(centre))) return;
      for (int i = 0; i < 3; ++i)  // a corner shared with a triangle probed before is not probed again
        if (!((t.checked >> i) & 1u) && hidden(*t.p[i], t.a[i])) return;
      t.checked = 7;
      split(t, queue);
    }
    out_.verdict = ProofVerdict::kProved;
  }
};

}  // namespace

CellProof prove_cell(const CellStrategy& strategy, const ProofOptions& options) {
  return Prover(strategy, options).run();
}

bool guard_misses(const CellStrategy& strategy, const Point& x) { return guard_misses(strategy, x, to_double(x)); }

bool guard_misses(const CellStrategy& strategy, const Point& x, const PointD& xd) {
  thread_local Point g;
  strategy.point_at(strategy.position_of(x, xd), g);
  return !strategy.ring().contains_segment(x, xd, g, to_double(g));
}

bool zones_meet_at(const CellStrategy& strategy, const Point& x) {
  const GuardCell& cell = strategy.cell();
  if (cell.kind != GuardKind::kMobile || strategy.ring().locate(x) < 0) return false;
  const int k = static_cast<int>(strategy.shadows().size());
  for (int j = 0; j < k; ++j)
    if (!strategy.pocket(j).empty() && strategy.pocket(j).locate(x) >= 0) return false;
  int inside = 0;
  for (int j = 0; j < k && inside < 2; ++j) {
    const Shadow& sh = strategy.shadows()[j];
    if (j < static_cast<int>(cell.radii.size()) && cell.radii[j] > 0 && closer_than(sh.corner, sh.end, x, cell.radii[j]))
      ++inside;
  }
  return inside >= 2;
}

std::string check_handover(int polygon_size, const std::vector<GuardCell>& cells) {
  // Directed edges of every cell: a polygon edge belongs to one cell, in the polygon's
  // direction; a diagonal to two, once each way.
  std::map<std::pair<int, int>, std::vector<int>> owners;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::vector<int>& v = cells[i].vertices;
    for (std::size_t e = 0; e < v.size(); ++e) owners[{v[e], v[(e + 1) % v.size()]}].push_back(static_cast<int>(i));
  }
  std::vector<int> parent(cells.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&parent](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  int diagonals = 0, boundary = 0;
  for (const auto& [edge, who] : owners) {
    const auto [a, b] = edge;
    if (who.size() != 1) return "edge " + std::to_string(a) + "-" + std::to_string(b) + " belongs to several cells";
    if (b == (a + 1) % polygon_size) {
      ++boundary;
      continue;
    }
    const auto back = owners.find({b, a});
    if (back == owners.end())
      return "diagonal " + std::to_string(a) + "-" + std::to_string(b) + " has a cell on one side only";
    if (a > b) continue;
    ++diagonals;
    const int x = find(who[0]), y = find(back->second[0]);
    if (x == y) return "the cells and their diagonals form a cycle";
    parent[x] = y;
  }
  if (boundary != polygon_size) return "the cells do not cover the polygon's boundary once";
  if (diagonals != static_cast<int>(cells.size()) - 1) return "the cells are not connected by their diagonals";
  return "";
}

}  // namespace guardspeed
