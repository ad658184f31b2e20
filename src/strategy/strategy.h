#pragma once
/// @file strategy.h
/// The event-triggered strategy of model §6: where each guard is for each intruder position.
/// A *guard cell* is a region with one guard: a piece, or one part of a split piece.
#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "geometry/exact_geometry.h"
#include "types.h"

namespace guardspeed {

struct Report;

/// A guard and the region it watches, as plain data.
struct GuardCell {
  int piece = 0;             ///< partition piece
  int part = 0;              ///< part of a split piece (0 otherwise)
  std::vector<int> pieces;   ///< the pieces of the delivered cell it belongs to (merge_cells)
  std::vector<int> vertices; ///< counter-clockwise polygon-vertex indices
  std::vector<Point> ring;   ///< the same, as points
  GuardKind kind = GuardKind::kStatic;
  Point position;            ///< static guards
  Roadmap roadmap;           ///< mobile guards
  std::vector<double> radii; ///< mobile guards: r_j, one per spoke
  double speed_ratio = 0;    ///< V_g* / V_e of this guard (0 for static)
};

/// Where a guard is on its roadmap: the hub (spoke -1), or arc length `along` on a spoke.
struct RoadmapPosition {
  int spoke = -1;
  double along = 0;
};

/// The shadow of one spoke's corner C_j seen from the hub: the ray l_j from C_j in direction
/// C_j - h, cut where it first leaves the cell, and the pocket it cuts off (hidden from h).
struct Shadow {
  Point corner;               ///< C_j
  Point end;                  ///< where l_j leaves the cell (C_j itself when it leaves at once)
  std::vector<Point> pocket;  ///< the part of the cell beyond l_j; empty when l_j has no length
};

/// The position map g of one guard cell (model §6). Beyond l_j (in the pocket): the spoke's end
/// b_j. In the dynamic zone D_j, the points of the cell outside the pocket within r_j of l_j, at
/// distance delta from l_j: the point at fraction 1 - delta/r_j along spoke j. Elsewhere: the hub.
/// Where zones overlap, the zone nearest its ray relative to its radius (smallest delta/r_j)
/// wins; the verifier reports the jump this causes. The map is (d_j/r_j)-Lipschitz otherwise.
class CellStrategy {
 public:
  explicit CellStrategy(GuardCell cell);

  const GuardCell& cell() const { return cell_; }
  /// The same cell with other zone radii (one per spoke) and the speed ratio they claim; the
  /// shadows, pockets and spokes do not depend on them, so nothing is rebuilt.
  void set_radii(const std::vector<double>& radii, double speed_ratio);
  const std::vector<Shadow>& shadows() const { return shadows_; }

  /// g(x) for a point x of the cell, as a roadmap position (`xd` is to_double(x)).
  RoadmapPosition position_of(const Point& x, const PointD& xd) const;
  RoadmapPosition position_of(const Point& x) const { return position_of(x, to_double(x)); }
  /// The cell's ring, with cached doubles for fast exact queries.
  const FilteredRing& ring() const { return ring_; }
  /// The exact point of a roadmap position (on a segment of the spoke's path).
  Point point_at(const RoadmapPosition& p) const;
  /// The same point written into `out` (which keeps its storage: no allocation once it is big
  /// enough); `out` must not be a point of this strategy.
  void point_at(const RoadmapPosition& p, Point& out) const;
  PointD point_at_d(const RoadmapPosition& p) const;
  /// Length of the shortest way between two positions along the roadmap (a tree).
  double roadmap_distance(const RoadmapPosition& a, const RoadmapPosition& b) const;
  /// The position reached from `from` after moving at most `step` along the roadmap toward `to`.
  RoadmapPosition advance(const RoadmapPosition& from, const RoadmapPosition& to, double step) const;
  /// Length of spoke j.
  double spoke_length(int j) const { return lengths_[j].back(); }
  /// Arc length along spoke j at each point of its path (0 at the hub).
  const std::vector<double>& spoke_arc_lengths(int j) const { return lengths_[j]; }
  /// The pocket of spoke j with cached doubles (empty when its ray has no length).
  const FilteredRing& pocket(int j) const { return pockets_[j]; }
  /// least_ratio_bound of spoke j's path at radius r: d_j / r rounded up from the exact d_j
  /// (the path's exact length bounds are built once per cell, shared by copies).
  double spoke_ratio_bound(int j, double r) const;
  /// proved_speed_ratio(cell().roadmap, radii), from those bounds.
  double proved_speed_ratio(const std::vector<double>& radii) const;

  /// A triangle the proof starts from, with its doubles in the frame at the ring's first vertex.
  struct CoverTriangle {
    std::array<Point, 3> p;
    std::array<PointD, 3> d;  ///< in the prover's frame
    std::array<PointD, 3> a;  ///< to_double of each corner
    int pocket = -2;  ///< inside pocket j (j >= 0), outside every pocket (-1), or not known (-2)
  };
  /// What the prover builds that does not depend on the zone radii (its first triangles), built
  /// once per cell by `make` and shared by copies and by proofs at other radii (set_radii).
  template <typename Make>
  const std::vector<CoverTriangle>& cover_triangles(Make&& make) const {
    std::call_once(cover_->once, [&] { cover_->triangles = make(); });
    return cover_->triangles;
  }
  /// The rest of what the prover works out that does not depend on the radii (its premises'
  /// roadmap, pocket and ray-distance tests), built once per cell by `make`, of the prover's
  /// own type T (always the same one), and shared like the first triangles.
  template <typename T, typename Make>
  const T& radius_free_cache(Make&& make) const {
    std::call_once(cover_->radius_free_once, [&] { cover_->radius_free = std::make_shared<T>(make()); });
    return *static_cast<const T*>(cover_->radius_free.get());
  }
  /// Sight checks the prover passed that do not depend on the radii either (a triangle of its
  /// subdivision, by key, seen whole from the hub or from a spoke's end): remembered across
  /// proofs of this cell at other radii.
  bool cover_check_passed(std::uint64_t key) const {
    const std::lock_guard<std::mutex> lock(cover_->mutex);
    return cover_->passed.count(key) > 0;
  }
  void note_cover_check_passed(std::uint64_t key) const {
    const std::lock_guard<std::mutex> lock(cover_->mutex);
    cover_->passed.insert(key);
  }
  /// The same for a triangle (key) seen whole from straight stretches of one leg of a spoke,
  /// given by their arc-length ends u0 <= u1 on that leg (the stretch's points depend on them
  /// alone, monotonically). The hull of a triangle and a segment is the union of the hulls of the
  /// triangle and the segment's parts, so a stretch within the union of stretches that passed
  /// passes too, at any radii.
  bool stretch_check_passed(std::uint64_t key, int leg, double u0, double u1) const;
  void note_stretch_check_passed(std::uint64_t key, int leg, double u0, double u1) const;

 private:
  struct CoverCache {
    std::once_flag once;
    std::vector<CoverTriangle> triangles;
    std::mutex mutex;
    std::unordered_set<std::uint64_t> passed;
    struct LegKey {
      std::uint64_t key;
      int leg;
      bool operator==(const LegKey& o) const { return key == o.key && leg == o.leg; }
    };
    struct LegHash {
      std::size_t operator()(const LegKey& k) const { return std::hash<std::uint64_t>()(k.key * 64 + k.leg); }
    };
    /// Per triangle and leg: disjoint arc-length intervals, sorted, each a union of stretches
    /// that passed.
    std::unordered_map<LegKey, std::vector<std::pair<double, double>>, LegHash> stretches;
    std::once_flag radius_free_once;
    std::shared_ptr<const void> radius_free;
    std::once_flag lengths_once;
    std::vector<PathLengthBounds> lengths;  // per spoke
  };
  GuardCell cell_;
  FilteredRing ring_;
  std::vector<Shadow> shadows_;
  std::vector<FilteredRing> pockets_;
  std::vector<std::pair<PointD, PointD>> rays_;  // corner and end of each shadow, as doubles
  std::vector<std::vector<double>> lengths_;  // cumulative arc length at each spoke path point
  std::vector<std::vector<Point>> legs_;      // each spoke path's steps points[k] - points[k - 1] (k >= 1)
  std::shared_ptr<CoverCache> cover_ = std::make_shared<CoverCache>();
};

struct MobilePlan;

/// The cell of a static guard at `at` over the sub-polygon `vertices` of piece `piece`.
/// The speed a mobile guard with `roadmap` and zone radii `radii` is claimed to need, V_g*/V_e:
/// max_j d_j / r_j with each spoke length d_j exact (the polyline through exact points), as a
/// double rounded up, so never below the exact value (docs/proof.md, Speed). 0 without spokes.
double proved_speed_ratio(const Roadmap& roadmap, const std::vector<double>& radii);

GuardCell static_guard_cell(const std::vector<Point>& points, int piece, int part, const std::vector<int>& vertices,
                            const Point& at);
/// The cell of mobile guard `m` (its roadmap, radii and speed) over `vertices`.
GuardCell mobile_guard_cell(const std::vector<Point>& points, int piece, const std::vector<int>& vertices,
                            const MobilePlan& m);

/// The guard cells of piece k of a report (one, or one per part of a split piece).
std::vector<GuardCell> piece_guard_cells(const Report& report, int k);

/// All guard cells of a report: of its delivered cells (report.cells) when merged, else in piece
/// order (parts in order within a split piece).
std::vector<GuardCell> guard_cells(const Report& report);

/// The whole-polygon strategy of model §6: the guard of cell i follows g_i(x) while the intruder
/// is in cell i, and g_i(p) with p the point nearest the intruder of the diagonal of cell i that
/// separates it from the intruder's cell.
class PolygonStrategy {
 public:
  PolygonStrategy(const std::vector<Point>& polygon, std::vector<GuardCell> cells);

  int size() const { return static_cast<int>(cells_.size()); }
  const CellStrategy& cell(int i) const { return cells_[i]; }
  const std::vector<Point>& polygon() const { return polygon_; }
  /// With holes, `polygon` is the cut polygon (cut_holes.h), whose cuts an intruder may cross:
  /// the floor is then `outer` minus the holes, for the intruder's moves and for sight.
  void set_holes(std::vector<Point> outer, std::vector<std::vector<Point>> holes) {
    outer_ = std::move(outer);
    holes_ = std::move(holes);
  }
  const std::vector<Point>& outer() const { return outer_.empty() ? polygon_ : outer_; }
  const std::vector<std::vector<Point>>& holes() const { return holes_; }

  /// A static cover or mixed plan (docs/static_cover.md): the cover's static guards, and per cell
  /// whether the cover holds it (its own guard is not part of the plan and stays put; some cover
  /// guard sees every point of it). The other cells are the plan's mobile cells.
  void set_static_cover(std::vector<Point> guards, std::vector<char> held) {
    cover_guards_ = std::move(guards);
    held_ = std::move(held);
  }
  const std::vector<Point>& cover_guards() const { return cover_guards_; }
  /// A mixed plan's patrols: segments ab whose guard stands at the point nearest to the intruder.
  void set_patrols(std::vector<std::array<Point, 2>> patrols) { patrols_ = std::move(patrols); }
  const std::vector<std::array<Point, 2>>& patrols() const { return patrols_; }
  bool held(int i) const { return !held_.empty() && held_[i]; }
  bool has_cover() const { return !held_.empty(); }

  /// A cell holding x (closed), trying `hint` and its neighbours first; -1 if x is outside P.
  int locate(const Point& x, int hint = -1) const;
  /// The target position of every guard for an intruder at x in cell `at`.
  std::vector<RoadmapPosition> targets(const Point& x, int at) const;
  /// The cells adjacent to cell i across a diagonal, with that diagonal's polygon vertices.
  struct Neighbour {
    int cell;
    int a, b;
  };
  const std::vector<Neighbour>& neighbours(int i) const { return adjacency_[i]; }

 private:
  std::vector<Point> polygon_;
  std::vector<Point> outer_;
  std::vector<std::vector<Point>> holes_;
  std::vector<CellStrategy> cells_;
  std::vector<std::vector<Neighbour>> adjacency_;
  std::vector<Point> cover_guards_;
  std::vector<std::array<Point, 2>> patrols_;
  std::vector<char> held_;
};

/// The whole-polygon strategy of a report's delivered plan (with its holes, if any): its cells;
/// for a delivered static cover or mixed plan, the cell plan's cells with the cover's guards, the
/// cells outside the plan's mobile cells held by the cover (their guards made static).
PolygonStrategy report_strategy(const Report& report);

}  // namespace guardspeed
