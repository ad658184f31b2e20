#pragma once
/// @file prove_strategy.h
/// Stage 7, verify, as a proof: that a guard following its position map g (model §6) sees the
/// intruder everywhere in its cell and never moves faster than its speed, or a counterexample.
///
/// The proof covers the cell by triangles. For each triangle T it bounds, with certified
/// floating-point margins, the set G(T) of guard positions g(x) for x in T (a spoke end, a
/// stretch of a spoke, the hub), and tests exactly that the convex hull of T and G(T) lies in the
/// cell: then every point of T sees every point of G(T) (the cell is simply connected, so a
/// hull whose sides lie in it lies in it). A triangle that fails is bisected; a triangle whose
/// centre or corners do not see their guard (exact test) is a counterexample. The map's speed
/// and continuity are proved from its premises: radii positive, the roadmap inside the cell,
/// pockets disjoint, and no two zones overlapping outside the pockets (exactly, or triangle by
/// triangle).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "strategy/strategy.h"

namespace guardspeed {

struct ProofOptions {
  int max_depth = 48;        ///< bisections of one triangle before the proof gives up there
  int max_subcells = 40000;  ///< triangles tested per cell before the proof gives up
  bool keep_certificate = false;  ///< record every leaf triangle and its guard set
  /// A triangle two overlapping zones both reach is a leaf when a line splits it into parts
  /// clear of one zone each (and it sees its guard sets); false: subdivided until one zone no
  /// longer reaches it (the same verdicts and counterexamples, with more triangles; for tests).
  bool separate_zones = true;
};

enum class ProofVerdict {
  kProved,    ///< every position of the cell sees its guard, and the map is continuous
  kFailed,    ///< a counterexample, checked exactly
  kUnproved,  ///< neither within the limits of ProofOptions
};
std::string proof_verdict_name(ProofVerdict v);

/// One leaf of a proof: a triangle of the cell and the guard positions of its points.
/// One zone that may reach a leaf: the leaf's distance range from shadow ray `spoke` (doubles,
/// widened by the prover's margin so that they bound the exact distances) and the arc-length
/// stretch of the spoke its guard sets cover (widened likewise: it holds the exact range
/// d_j (1 - min(1, delta_max / r_j)) .. d_j (1 - delta_min / r_j)).
struct LeafZone {
  int spoke = -1;
  double delta_lo = 0, delta_hi = 0;
  double along0 = 0, along1 = 0;
};

/// What one group of a leaf's guard set is: the hub, spoke `spoke`'s end (its pocket's guard), or
/// a straight stretch of leg `leg` (0-based) of spoke `spoke`.
struct GuardSetTag {
  enum Kind { kHub, kSpokeEnd, kStretch } kind = kHub;
  int spoke = -1, leg = -1;
};

/// Two zones of a cell and how their pair is settled: rays at least r_a + r_b apart (exact squared
/// distance) never meet; nearer ones are settled leaf by leaf (no leaf reached by both).
struct ZonePair {
  int a = 0, b = 0;
  Rational squared_distance;
  bool overlapping = false;
};

/// How a leaf that zones a and b both reach holds no point of both (so the map cannot jump
/// there): the line through p and q, where the leaf's part on its left (closed) lies at least
/// r_a from ray a, and its part on the right at least r_b from ray b.
struct ZoneSeparation {
  int a = -1, b = -1;
  Point p, q;
};

struct ProofSubcell {
  std::array<Point, 3> triangle;  ///< counter-clockwise
  /// Sets whose union holds g(x) for every x of the triangle; the hull of the triangle and each
  /// set lies in the cell (single points, or straight stretches of a spoke).
  std::vector<std::vector<Point>> guard;
  std::vector<GuardSetTag> tags;  ///< one per guard set
  std::string region;             ///< "pocket j", "hub", "zone j", or a combination
  std::vector<LeafZone> zones;    ///< every zone that may reach it
  std::vector<ZoneSeparation> separations;  ///< one per pair of overlapping zones that both reach it
};

/// The outcome of prove_cell.
struct CellProof {
  ProofVerdict verdict = ProofVerdict::kUnproved;
  std::string reason;     ///< empty when proved: "visibility", "jump", "speed", "roadmap", "radius", "limit"
  int subcells = 0;       ///< leaf triangles of the proof (1 for a static guard: the kernel test)
  int tested = 0;         ///< triangles tested, leaves and split ones
  int depth = 0;          ///< deepest bisection used
  double lipschitz = 0;   ///< the map's constant max_j d_j / r_j (0 for a static guard)
  std::optional<Point> counterexample;        ///< an intruder position that breaks the claim
  std::optional<Point> counterexample_guard;  ///< where the guard is then (or a second position)
  std::vector<ProofSubcell> certificate;      ///< with keep_certificate
  std::vector<ZonePair> zone_pairs;           ///< with keep_certificate: every pair of zones
};

/// Proves (or refutes) the strategy of one guard cell against the speed ratio it claims.
CellProof prove_cell(const CellStrategy& strategy, const ProofOptions& options);

/// Exact: the guard of `strategy` does not see the intruder at x, a point of its cell (a
/// counterexample, as prove_cell would report it). Cheap: one map evaluation and one sight line,
/// so a counterexample found at one zone scale is tried first at the next.
bool guard_misses(const CellStrategy& strategy, const Point& x);
/// The same with x's doubles given (`xd` is to_double(x)).
bool guard_misses(const CellStrategy& strategy, const Point& x, const PointD& xd);

/// Exact: x lies in the cell, outside every pocket, strictly inside two zones or more. The map
/// jumps there, and so on a neighbourhood of x: no proof at these radii can pass (prove_cell
/// reports such a point as a "jump"). Zones grow with the radii, so x stays a witness at any
/// larger zone scale.
bool zones_meet_at(const CellStrategy& strategy, const Point& x);

/// The premises of the whole-polygon hand-over (model §6): the cells meet only along diagonals,
/// each diagonal between exactly two cells, and the cells and diagonals form a tree. Then the
/// regions beyond two diagonals of a cell meet only through that cell, and a guard that follows
/// g_i of the point of the diagonal nearest the intruder keeps the constant of g_i. Returns the
/// empty string when they hold, else what fails.
std::string check_handover(int polygon_size, const std::vector<GuardCell>& cells);

/// An exact ear-clipping triangulation of a simple ring (counter-clockwise); zero-area ears of
/// straight vertices are dropped.
std::vector<std::array<Point, 3>> triangulate_ring(const std::vector<Point>& ring);
/// triangulate_ring's triangles as indices into `ring`.
std::vector<std::array<int, 3>> triangulate_ring_indices(const std::vector<Point>& ring);

}  // namespace guardspeed
