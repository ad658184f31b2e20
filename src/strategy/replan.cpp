#include "strategy/replan.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "geometry/exact_geometry.h"
#include "geometry/star_region.h"
#include "parallel_for.h"
#include "strategy/plan_guards.h"
#include "strategy/prove_strategy.h"
#include "strategy/plan_mobile_guard.h"

namespace guardspeed {

namespace {

CellCheck check(const GuardCell& c, const SolveOptions& options) {
  return verify_cell(CellStrategy(c), options.verify_options);
}

struct Shrunk {
  double scale = 1;
  CellCheck check;
};

/// The largest common radius scale s < 1 the prover accepts, to within 0.5%: halving from 1/2
/// down to 1/1024 until one is proved, then bisection (geometric) of the bracket [s, 2s] until
/// its ends are within a factor 1.005. Every scale tried is proved or refuted, so the answer is
/// a proved plan and no scale above it by more than 0.5% was proved.
std::optional<Shrunk> shrink_zones(const GuardCell& c, const SolveOptions& options) {
  // The cell with every radius scaled by s: one strategy, its radii set per scale (its shadows,
  // first triangles and radius-free sight checks are kept across the proofs).
  // A counterexample of a failed proof is tried first at the next scale (one exact sight test,
  // and where the zones meet): where it still refutes, that proof would fail too (it is sound),
  // so the search takes the same steps without it.
  CellStrategy strategy(c);
  std::vector<Point> witnesses;
  const auto at = [&](double s) {
    std::vector<double> radii = c.radii;
    for (double& r : radii) r *= s;
    strategy.set_radii(radii, strategy.proved_speed_ratio(radii));
    for (const Point& x : witnesses)
      if (guard_misses(strategy, x) || zones_meet_at(strategy, x)) return CellCheck{};
    CellCheck k = verify_cell(strategy, options.verify_options);
    if ((k.reason == "visibility" || k.reason == "jump") && k.counterexample) witnesses.push_back(*k.counterexample);
    return k;
  };
  double lo = 0, hi = 1;
  std::optional<CellCheck> found;
  for (double s = 0.5; s >= 1.0 / 1024; s /= 2) {
    CellCheck k = at(s);
    if (k.ok()) {
      lo = s;
      found = std::move(k);
      break;
    }
    hi = s;
  }
  if (!found) return std::nullopt;
  while (hi / lo > 1.005) {
    const double mid = std::sqrt(lo * hi);
    CellCheck k = at(mid);
    if (k.ok()) {
      lo = mid;
      found = std::move(k);
    } else {
      hi = mid;
    }
  }
  return Shrunk{lo, std::move(*found)};
}

}  // namespace

std::optional<double> largest_proved_radius_scale(const GuardCell& cell, const SolveOptions& options) {
  const std::optional<Shrunk> s = shrink_zones(cell, options);
  if (!s) return std::nullopt;
  return s->scale;
}

namespace {

void apply_scale(MobilePlan& m, double s) {
  for (double& r : m.speed.radii) r *= s;
  m.speed.ratio = proved_speed_ratio(m.roadmap, m.speed.radii);
  m.speed.binding = {"visibility"};
}

/// One verified side of a cut: a part with its guard.
struct Side {
  PiecePart part;
  std::optional<MobilePlan> mobile;
  CellCheck check;
  double scale = 1;
  double ratio() const { return mobile ? mobile->speed.ratio : 0; }
};

/// Plans a side on its own (static if it has a kernel, else mobile, with smaller zones if
/// needed) and verifies it; nullopt when it does not verify.
std::optional<Side> plan_side(const std::vector<Point>& points, int piece, const std::vector<int>& vertices,
                              const SolveOptions& options) {
  Side side;
  side.part.vertices = vertices;
  side.part.geometry = analyse_piece(points, vertices);
  if (!side.part.geometry.kernel_empty()) {
    side.part.plan = PlanKind::kStatic;
    side.check = check(static_guard_cell(points, piece, 0, vertices, *side.part.geometry.kernel_point), options);
    if (!side.check.ok()) return std::nullopt;
    return side;
  }
  side.part.plan = PlanKind::kMobile;
  MobilePlan m = plan_mobile_guard(points, vertices, side.part.geometry, options);
  side.check = check(mobile_guard_cell(points, piece, vertices, m), options);
  if (!side.check.ok()) {
    const std::optional<Shrunk> s = shrink_zones(mobile_guard_cell(points, piece, vertices, m), options);
    if (!s) return std::nullopt;
    apply_scale(m, s->scale);
    side.scale = s->scale;
    side.check = s->check;
  }
  side.mobile = std::move(m);
  return side;
}

/// Cuts `vertices` into sides that verify: the single diagonal whose two sides both verify with
/// the lowest speed, else the most balanced diagonal, recursively.
void cut_until_verified(const std::vector<Point>& points, int piece, const std::vector<int>& vertices,
                        const SolveOptions& options, std::vector<Side>& out, std::vector<Diagonal>& cuts) {
  const std::vector<std::pair<int, int>> diagonals = piece_diagonals(points, vertices);
  const int m = static_cast<int>(vertices.size());
  std::optional<std::tuple<double, std::pair<int, int>>> best;
  std::optional<std::pair<Side, Side>> best_sides;
  for (const auto& d : diagonals) {
    auto [a, b] = split_cycle(vertices, d.first, d.second);
    std::optional<Side> sa = plan_side(points, piece, a, options);
    if (!sa) continue;
    std::optional<Side> sb = plan_side(points, piece, b, options);
    if (!sb) continue;
    const double cost = std::max(sa->ratio(), sb->ratio());
    if (!best || cost < std::get<0>(*best)) {
      best = std::make_tuple(cost, d);
      best_sides = std::make_pair(std::move(*sa), std::move(*sb));
    }
  }
  if (best) {
    const auto& d = std::get<1>(*best);
    cuts.push_back({std::min(vertices[d.first], vertices[d.second]), std::max(vertices[d.first], vertices[d.second])});
    out.push_back(std::move(best_sides->first));
    out.push_back(std::move(best_sides->second));
    return;
  }
  // No single cut verifies: cut as evenly as possible and go on with each side.
  if (diagonals.empty())  // a triangle: its static guard always verifies
    throw std::logic_error("re-planning: a triangle failed verification");
  std::pair<int, int> even = diagonals.front();
  for (const auto& d : diagonals) {
    const int k = d.second - d.first, e = even.second - even.first;
    if (std::abs(2 * k - m) < std::abs(2 * e - m)) even = d;
  }
  cuts.push_back({std::min(vertices[even.first], vertices[even.second]), std::max(vertices[even.first], vertices[even.second])});
  auto [a, b] = split_cycle(vertices, even.first, even.second);
  for (const std::vector<int>& side : {a, b}) {
    if (std::optional<Side> s = plan_side(points, piece, side, options)) out.push_back(std::move(*s));
    else cut_until_verified(points, piece, side, options, out, cuts);
  }
}

}  // namespace

namespace {

/// A guard cell of a piece, with its check.
struct CellState {
  GuardCell cell;
  CellCheck check;
  int mobile = -1;                // index into the piece's mobile guards
  std::optional<Shrunk> shrunk;   // smaller zones that verify, for a failing mobile guard
};

/// A piece's plan as computed, checked but not yet re-planned.
struct CheckedPiece {
  PieceVerification verdict;
  std::vector<CellState> cells;
};

/// Checks every guard cell of piece k and, when re-planning is on, looks for smaller zones for
/// each failing mobile guard. Reads the report only, so pieces can be checked in parallel.
CheckedPiece check_piece(const Report& report, int k, const SolveOptions& options) {
  const std::vector<MobilePlan>& mobile = report.mobile[k];
  CheckedPiece out;
  PieceVerification& v = out.verdict;
  v.paper_speed_ratio = piece_speed_ratio(mobile);
  v.paper_guards = guard_count(report.plans[k]);
  for (GuardCell& c : piece_guard_cells(report, k)) {
    CellState s;
    for (std::size_t i = 0; i < mobile.size(); ++i)
      if (c.kind == GuardKind::kMobile && mobile[i].part == c.part) s.mobile = static_cast<int>(i);
    s.check = check(c, options);
    if (!s.check.ok() && options.replan && c.kind == GuardKind::kMobile) s.shrunk = shrink_zones(c, options);
    s.cell = std::move(c);
    accumulate(v.check, s.check);
    out.cells.push_back(std::move(s));
  }
  v.status = verify_status_of(v.check.proof);
  return out;
}

/// Re-plans piece k in place when its check failed (and options.replan is set).
PieceVerification finish_piece(Report& report, int k, const SolveOptions& options, CheckedPiece checked) {
  const std::vector<Point>& points = report.polygon.vertices;
  PiecePlan& plan = report.plans[k];
  std::vector<MobilePlan>& mobile = report.mobile[k];
  PieceVerification v = std::move(checked.verdict);
  std::vector<CellState>& cells = checked.cells;
  if (v.status == VerifyStatus::kProved) return v;
  v.paper_check = v.check;
  if (!options.replan) return v;
  // 1. Smaller zones for each failing mobile guard; 2. more guards where that does not verify.
  std::vector<Side> sides;  // the final parts, when the piece is cut further
  std::vector<Diagonal> cuts;
  bool recut = false;
  for (CellState& s : cells) {
    if (s.check.ok()) continue;
    if (s.shrunk) {  // found by check_piece
      apply_scale(mobile[s.mobile], s.shrunk->scale);
      s.check = s.shrunk->check;
      v.radius_scale = std::min(v.radius_scale, s.shrunk->scale);
      if (v.replan.empty()) v.replan = "smaller zones";
      continue;
    }
    recut = true;
  }
  if (recut) {
    // Rebuild the piece as parts: cells that verify are kept; the others are cut.
    for (CellState& s : cells) {
      if (s.check.ok()) {
        Side kept;
        kept.part.vertices = s.cell.vertices;
        kept.part.geometry = plan.plan == PlanKind::kSplit ? plan.parts[s.cell.part].geometry : plan.geometry;
        kept.part.plan = s.cell.kind == GuardKind::kStatic ? PlanKind::kStatic : PlanKind::kMobile;
        if (s.mobile >= 0) kept.mobile = mobile[s.mobile];
        kept.check = s.check;
        sides.push_back(std::move(kept));
      } else {
        cut_until_verified(points, k, s.cell.vertices, options, sides, cuts);
      }
    }
    const bool was_split = plan.plan == PlanKind::kSplit;
    plan.plan = PlanKind::kSplit;
    if (!was_split) {
      plan.split = cuts.front();
      cuts.erase(cuts.begin());
    }
    plan.replan_cuts = cuts;
    plan.parts.clear();
    plan.guards.clear();
    mobile.clear();
    for (std::size_t i = 0; i < sides.size(); ++i) {
      Side& side = sides[i];
      Guard g;
      g.part = static_cast<int>(i);
      if (side.mobile) {
        g.kind = GuardKind::kMobile;
        side.mobile->part = static_cast<int>(i);
        mobile.push_back(std::move(*side.mobile));
      } else {
        g.kind = GuardKind::kStatic;
        g.position = side.part.geometry.kernel_point;
      }
      plan.guards.push_back(g);
      plan.parts.push_back(std::move(side.part));
    }
    v.replan = "more guards";
  }
  // The final plan's checks.
  v.check = CellCheck{};
  if (recut) {
    for (const Side& side : sides) accumulate(v.check, side.check);
  } else {
    for (const CellState& s : cells) accumulate(v.check, s.check);
  }
  v.status = v.check.ok() ? VerifyStatus::kProved : VerifyStatus::kUnproved;
  return v;
}

}  // namespace

void verify_report(Report& report, const SolveOptions& options, const ProgressFn& progress) {
  const int pieces = static_cast<int>(report.plans.size());
  // Checking, and looking for smaller zones where a check fails, read the report only and are
  // independent per piece: one worker per core, each taking the next piece, results stored in
  // piece order (the same on every run). Applying the results, and cutting pieces where no zone
  // size verifies, call the solvers (Ipopt and OMPL are not re-entrant), so they run afterwards,
  // in order, on the failures alone.
  std::vector<CheckedPiece> checked(pieces);
  std::atomic<int> done{0};
  int reported = 0;  // worker 0 reports for all
  parallel_for(pieces, worker_threads(options), [&](int k, int worker) {
    checked[k] = check_piece(report, k, options);
    const int n = ++done;
    if (worker == 0 && progress && n / 2000 > reported) {
      reported = n / 2000;
      progress("  checked " + std::to_string(n) + " / " + std::to_string(pieces));
    }
  });
  report.verification.assign(pieces, PieceVerification{});
  // The failures, re-planned in piece order; with the closed-form solver (re-entrant) and no OMPL
  // comparison, one worker per core: each piece's re-plan writes its own plan alone, so the
  // result is the same on any number of threads.
  std::vector<int> failing;
  for (int k = 0; k < pieces; ++k) {
    if (checked[k].verdict.status == VerifyStatus::kProved) report.verification[k] = std::move(checked[k].verdict);
    else failing.push_back(k);
  }
  const bool reentrant = options.solver == solvers::SolverKind::kClosedForm && !options.ompl;
  std::atomic<int> replanned{0};
  int said = 0;  // worker 0 reports for all
  parallel_for(static_cast<int>(failing.size()), reentrant ? worker_threads(options) : 1, [&](int i, int worker) {
    const int k = failing[i];
    report.verification[k] = finish_piece(report, k, options, std::move(checked[k]));
    const int n = ++replanned;
    if (worker == 0 && progress && n / 500 > said) {
      said = n / 500;
      progress("  re-planned " + std::to_string(said * 500) + " of " + std::to_string(failing.size()) + " pieces");
    }
  });
  report.guards_total = 0;
  report.speed_ratio = 0;
  for (int k = 0; k < pieces; ++k) {
    report.guards_total += guard_count(report.plans[k]);
    report.speed_ratio = std::max(report.speed_ratio, piece_speed_ratio(report.mobile[k]));
  }
}

}  // namespace guardspeed
