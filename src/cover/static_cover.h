#pragma once
/// @file static_cover.h
/// The static cover (the art gallery problem with point guards, docs/static_cover.md): the
/// fewest points of the floor whose closed visibility polygons together cover it, holes
/// included. An iterative integer program over finite sets of guard candidates and witnesses
/// (after Couto, de Rezende and de Souza, and Tozoni, de Rezende and de Souza's AGSol), solved
/// by CBC; every delivered cover proved exactly, irredundant, with a certified lower bound.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "types.h"

namespace guardspeed::cover {

struct StaticCoverOptions {
  /// Stop (the cover is then `kUnfinished`) after this many seconds of the cover's own work;
  /// 0: no limit.
  double time_limit_seconds = 0;
  int max_iterations = 500;       ///< rounds of integer program and proof
  double ilp_seconds = 60;        ///< CBC's budget per round (the round's best cover is kept)
  int max_pieces_per_triangle = 4096;  ///< proof pieces of one triangle before giving up there
  int threads = 1;                ///< proof workers (the result does not depend on it)
  /// Guard candidates at the ends and crossings of the walls' extensions at reflex vertices.
  bool chord_candidates = true;
  /// Patrols (docs/static_cover.md): mobile guards that follow the intruder's projection on a
  /// segment, at the intruder's speed; offered when this cap on V_g/V_e is at least 1 (0: none).
  /// Floors without holes only.
  double patrol_speed_cap = 0;
  /// Rounds in which patrols are formed through the proved cover's static guards.
  int patrol_passes = 3;
};

/// A proved mobile guard's cell that a mixed plan may use instead of static guards there: the
/// triangles of the floor's triangulation it consists of (its own proof holds for them, and its
/// hand-over, docs/proof.md, needs no other guard to own a cell).
struct MobileCellOffer {
  std::vector<int> triangles;
  double speed_ratio = 0;
};

enum class CoverVerdict {
  kProved,      ///< every point of the floor is seen by a guard: `pieces` is the proof
  kUnfinished,  ///< the time or round limit came first (`reason`)
};

/// A piece of the proof: a convex polygon of the floor that one guard sees entirely (the convex
/// hull of the piece and the guard lies in the floor).
struct CoverPiece {
  std::vector<Point> polygon;  ///< counter-clockwise
  int guard = 0;               ///< index into StaticCover::guards (-1 for a patrol's piece)
  int triangle = 0;            ///< the triangle of the floor's triangulation it lies in
  int patrol = -1;             ///< >= 0: held by that patrol (index into StaticCover::patrols)
  /// How its patrol sees it: 0 from a (the piece lies where the patrol stands at a:
  /// (x - a).(b - a) <= 0), 1 from b likewise, 2 from every point of ab (the convex hull of the
  /// piece, a and b lies in the floor), 3 from the foot of the perpendicular on ab (the piece's
  /// projection lies on ab, and the hull of the piece and its projection lies in the floor).
  int end = 0;
};

/// A patrol: a mobile guard on the segment ab (in the floor) that stands at the point of ab
/// nearest to the intruder (its orthogonal projection, clamped to a and b). The projection onto a
/// convex set moves no faster than the point projected, so the patrol needs only the intruder's
/// speed; the intruder is in its sight wherever one of its pieces holds it (docs/static_cover.md).
struct Patrol {
  Point a, b;
  double speed_ratio = 1;  ///< V_g / V_e needed: 1
  Point private_witness;   ///< a point of its pieces no other guard of the plan sees
};

struct StaticCover {
  CoverVerdict verdict = CoverVerdict::kUnfinished;
  std::string reason;                  ///< why unfinished ("time limit", "round limit")
  std::vector<Point> guards;           ///< in the order found; exact points of the floor
  std::vector<CoverPiece> pieces;      ///< the proof, triangle by triangle (outside mobile cells)
  /// Mixed plans: the offered mobile cells chosen (indices, ascending) and their triangles; the
  /// static guards see every other triangle. Empty for a static cover.
  std::vector<int> mobile_cells;
  std::vector<std::vector<int>> mobile_cell_triangles;
  /// Mixed plans: patrols, each counted as one guard.
  std::vector<Patrol> patrols;
  /// Every guard of the plan: static, mobile cells and patrols.
  int total_guards() const { return static_cast<int>(guards.size() + mobile_cells.size() + patrols.size()); }
  /// Who sees piece p whole, numbering the static guards first, then the patrols.
  int holder(const CoverPiece& p) const { return p.patrol >= 0 ? static_cast<int>(guards.size()) + p.patrol : p.guard; }
  /// The floor's triangulation the pieces refer to (indices into the outer ring's vertices, then
  /// each hole's), so that a checker can see the pieces fill the floor.
  std::vector<std::array<int, 3>> triangles;
  /// Per guard: a witness no other guard sees (exact), so that no guard can be dropped.
  std::vector<Point> private_witness;
  /// Witnesses whose visibility polygons are pairwise disjoint: no point sees two, so every
  /// static cover has at least this many guards.
  std::vector<Point> lower_bound_witnesses;
  int lower_bound() const { return static_cast<int>(lower_bound_witnesses.size()); }
  /// The last integer program was solved to optimality: no cover from the final candidates
  /// that sees the final witnesses is smaller.
  bool discretisation_optimal = false;
  int iterations = 0;
  int witnesses = 0;
  int candidates = 0;
  double seconds = 0;          ///< wall time of the cover's own work
  double ilp_seconds = 0;      ///< of which in CBC
  double visibility_seconds = 0;  ///< of which in visibility polygons and the sight matrix
  double proof_seconds = 0;    ///< of which in the proof
};

using CoverProgress = std::function<void(const std::string&)>;

/// Computes a proved static cover of the validated polygon (outer ring and holes), given its
/// triangulation (triangulate_polygon). Deterministic for given options. With `mobile` (pairwise
/// disjoint sets of triangles), a mixed plan: the fewest static guards plus offered mobile cells
/// such that every point of the floor lies in a chosen cell or is seen by a static guard.
StaticCover solve_static_cover(const Polygon& polygon, const Triangulation& triangulation,
                               const StaticCoverOptions& options, const CoverProgress& progress = {},
                               const std::vector<MobileCellOffer>& mobile = {});

/// Exact check of a cover's proof, independent of how it was found: every piece is convex,
/// its guard (or its patrol, in the way it says) sees it whole, and the pieces of each triangle of `triangulation` add up to the
/// triangle's area, except for the triangles of the chosen mobile cells (each in one cell, with no
/// pieces). Returns "" when it holds, else what fails.
std::string check_cover_proof(const Polygon& polygon, const Triangulation& triangulation, const StaticCover& cover);

}  // namespace guardspeed::cover
