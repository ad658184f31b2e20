#include "strategy/plan_mobile_guard.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "error.h"
#include "exact_roadmap.h"
#include "geometry/exact_geometry.h"
#include "geometry/star_region.h"
#include "joint_program.h"
#include "ompl_roadmap.h"
#include "speed_program.h"
#include "strategy/strategy.h"

namespace guardspeed {

namespace {

constexpr double kFeasibilityMargin = 0x1p-42;

/// The fan triangle of star region `star` (star-shaped from its first vertex) holding p, as
/// half-planes a.x <= c; empty if none holds it.
solvers::Cell fan_cell(const std::vector<Point>& star, const Point& p) {
  solvers::Cell cell;
  for (std::size_t k = 1; k + 1 < star.size(); ++k) {
    const std::vector<Point> tri{star[0], star[k], star[k + 1]};
    if (twice_signed_area(tri) <= 0 || locate_in_polygon(tri, p) < 0) continue;
    for (int e = 0; e < 3; ++e) {
      const PointD a = to_double(tri[e]), b = to_double(tri[(e + 1) % 3]);
      const double nx = b.y - a.y, ny = -(b.x - a.x);  // outward normal of a counter-clockwise edge
      cell.halfplanes.push_back({nx, ny, nx * a.x + ny * a.y});
    }
    return cell;
  }
  return cell;
}

/// A cell that pins p (when no convex cell around it is known).
solvers::Cell pin(const Point& p) {
  const PointD d = to_double(p);
  return solvers::Cell{{{1, 0, d.x}, {-1, 0, -d.x}, {0, 1, d.y}, {0, -1, -d.y}}};
}

struct Candidate {
  Roadmap roadmap;
  double ratio;
};

/// The roadmap at hub h and ends b, if it is valid exactly: every corner without a spoke still
/// sees around from h, every end lies in its star region, every leg is a straight segment in the
/// piece. Its ratio is the closed-form optimum for those legs.
std::optional<Candidate> verified(const std::vector<Point>& points, const std::vector<Point>& ring,
                                  const std::vector<int>& reflex, const std::vector<std::vector<Point>>& stars,
                                  const Roadmap& fixed, const Point& h, const std::vector<Point>& b, double ve) {
  if (locate_in_polygon(ring, h) < 0) return std::nullopt;
  Roadmap r;
  r.hub = h;
  r.builder = fixed.builder + "+joint";
  for (std::size_t k = 0; k < reflex.size(); ++k) {
    const bool has_spoke = std::any_of(fixed.spokes.begin(), fixed.spokes.end(),
                                       [&](const Spoke& s) { return s.corner == reflex[k]; });
    if (!has_spoke && locate_in_polygon(stars[k], h) < 0) return std::nullopt;
  }
  for (std::size_t j = 0; j < fixed.spokes.size(); ++j) {
    const int k = static_cast<int>(std::find(reflex.begin(), reflex.end(), fixed.spokes[j].corner) - reflex.begin());
    if (locate_in_polygon(stars[k], b[j]) < 0 || !segment_in_polygon(ring, h, b[j])) return std::nullopt;
    Spoke s;
    s.corner = fixed.spokes[j].corner;
    s.path.points = {h, b[j]};
    s.path.length = segment_length(h, b[j]);
    r.spokes.push_back(std::move(s));
  }
  const double ratio = solvers::solve_closed_form(solvers::make_speed_program(points, reflex, r, ve)).ratio;
  return Candidate{std::move(r), ratio};
}

/// The largest verified step from the fixed roadmap toward a solver's answer: the whole step,
/// else half of it, and so on down to 1/1024.
std::optional<Candidate> backtrack(const std::vector<Point>& points, const std::vector<Point>& ring,
                                   const std::vector<int>& reflex, const std::vector<std::vector<Point>>& stars,
                                   const Roadmap& fixed, const solvers::JointSolution& s, double ve) {
  for (double alpha = 1; alpha > 1e-3; alpha /= 2) {
    auto mix = [&](const Point& from, const std::array<double, 2>& to) {
      const PointD f = to_double(from);
      return Point{Rational(f.x + alpha * (to[0] - f.x)), Rational(f.y + alpha * (to[1] - f.y))};
    };
    std::vector<Point> ends;
    for (std::size_t j = 0; j < fixed.spokes.size(); ++j) ends.push_back(mix(fixed.spokes[j].path.points.back(), s.ends[j]));
    if (auto c = verified(points, ring, reflex, stars, fixed, mix(fixed.hub, s.hub), ends, ve)) return c;
  }
  return std::nullopt;
}

}  // namespace

MobilePlan plan_mobile_guard(const std::vector<Point>& points, const std::vector<int>& cycle,
                             const PieceGeometry& g, const SolveOptions& options, double give_up_above,
                             const std::vector<std::vector<Point>>* star_regions) {
  std::vector<std::vector<Point>> computed;
  if (!star_regions) {
    std::vector<int> positions;
    for (int corner : g.reflex)
      positions.push_back(static_cast<int>(std::find(cycle.begin(), cycle.end(), corner) - cycle.begin()));
    computed = exact_star_regions(points, cycle, positions);
  }
  const std::vector<std::vector<Point>>& stars = star_regions ? *star_regions : computed;
  const solvers::CornerDistances corners(points, g.reflex);  // once for every candidate hub's program
  const auto score = [&](const Roadmap& r) {
    return solvers::solve_closed_form(solvers::make_speed_program(corners, r, options.evader_speed)).ratio;
  };
  MobilePlan plan;
  if (give_up_above < std::numeric_limits<double>::infinity()) {
    if (options.ompl || options.joint || options.solver != solvers::SolverKind::kClosedForm)
      throw Error("plan_mobile_guard: a speed limit needs the closed-form solver, without OMPL or --joint");
    // The closed-form ratio is the roadmap's score; the margin below only raises it.
    std::optional<Roadmap> within =
        roadmap::build_exact_roadmap_within(points, cycle, g.reflex, stars, score, give_up_above);
    if (!within) {
      plan.speed.ratio = std::numeric_limits<double>::infinity();
      return plan;
    }
    plan.roadmap = std::move(*within);
  } else {
    plan.roadmap = roadmap::build_exact_roadmap(points, cycle, g.reflex, stars, score);
  }
  plan.exact_roadmap_ratio = score(plan.roadmap);
  if (options.ompl)
    plan.roadmap = roadmap::build_ompl_roadmap(cycle_points(points, cycle), plan.roadmap, g.reflex, stars,
                                               *options.ompl, &plan.ompl_fallbacks);
  plan.program = solvers::make_speed_program(points, g.reflex, plan.roadmap, options.evader_speed);
  plan.speed = solvers::solve_speed(plan.program, options.solver);
  plan.closed_form_ratio = solvers::solve_closed_form(plan.program).ratio;
  // The joint program only applies to straight legs (a bent leg's length is not |h - b|).
  const bool straight = std::all_of(plan.roadmap.spokes.begin(), plan.roadmap.spokes.end(),
                                    [](const Spoke& s) { return s.path.points.size() == 2; });
  if (options.joint && straight && !plan.roadmap.spokes.empty()) {
    solvers::JointProgram jp;
    jp.radii = plan.program;
    jp.hub = {plan.roadmap.hub.x.get_d(), plan.roadmap.hub.y.get_d()};
    for (const Spoke& s : plan.roadmap.spokes) {
      const Point& b = s.path.points.back();
      jp.ends.push_back({b.x.get_d(), b.y.get_d()});
      const int k = static_cast<int>(std::find(g.reflex.begin(), g.reflex.end(), s.corner) - g.reflex.begin());
      solvers::Cell cell = fan_cell(stars[k], b);
      jp.end_cells.push_back(cell.halfplanes.empty() ? pin(b) : cell);
    }
    for (std::size_t k = 0; k < g.reflex.size(); ++k) {
      if (locate_in_polygon(stars[k], plan.roadmap.hub) < 0) continue;
      solvers::Cell cell = fan_cell(stars[k], plan.roadmap.hub);
      jp.hub_cells.push_back(cell.halfplanes.empty() ? pin(plan.roadmap.hub) : cell);
    }
    if (jp.hub_cells.empty()) jp.hub_cells.push_back(pin(plan.roadmap.hub));
    const std::vector<Point> ring = cycle_points(points, cycle);
    JointReport report;
    report.fixed_ratio = plan.closed_form_ratio;
    std::optional<Candidate> best;
    for (const auto& solve : {&solvers::solve_joint_ipopt, &solvers::solve_joint_nlopt}) {
      const solvers::JointSolution s = solve(jp);
      std::optional<Candidate> c = backtrack(points, ring, g.reflex, stars, plan.roadmap, s, options.evader_speed);
      const double ratio = c ? std::min(c->ratio, report.fixed_ratio) : report.fixed_ratio;
      (s.solver == "ipopt" ? report.ipopt_ratio : report.nlopt_ratio) = ratio;
      (s.solver == "ipopt" ? report.ipopt_status : report.nlopt_status) =
          solvers::status_name(s.status) + (c ? "" : " (no verified improvement)");
      if (c && c->ratio < report.fixed_ratio && (!best || c->ratio < best->ratio)) best = std::move(c);
    }
    if (best) {
      plan.roadmap = std::move(best->roadmap);
      plan.program = solvers::make_speed_program(points, g.reflex, plan.roadmap, options.evader_speed);
      plan.speed = solvers::solve_speed(plan.program, options.solver);
      plan.closed_form_ratio = solvers::solve_closed_form(plan.program).ratio;
    }
    plan.joint = report;
  }
  // The solvers meet the constraints r_j + r_k <= |C_j - C_k| in floating point, so a binding
  // pair may overlap by a rounding error in exact arithmetic, and the map would jump there.
  // Radii 2^-42 smaller make every constraint hold exactly (the prover checks it), at a speed
  // 2^-42 higher.
  // The claim is max_j d_j / r_j with the exact spoke lengths, as the least double above it (the
  // solver's lengths are doubles that may fall short of the exact ones).
  for (double& r : plan.speed.radii) r *= 1 - kFeasibilityMargin;
  if (plan.speed.radii.size() == plan.roadmap.spokes.size())
    plan.speed.ratio = proved_speed_ratio(plan.roadmap, plan.speed.radii);
  else
    plan.speed.ratio /= 1 - kFeasibilityMargin;
  return plan;
}

}  // namespace guardspeed
