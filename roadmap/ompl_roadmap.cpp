// The only translation unit that includes OMPL.
#include "ompl_roadmap.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>

#include "error.h"
#include "geodesic.h"
#include "geometry/exact_geometry.h"

namespace guardspeed::roadmap {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Point exact_of(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {Rational(v->values[0]), Rational(v->values[1])};
}

/// Valid states lie in the closed piece, tested exactly.
class InPiece : public ob::StateValidityChecker {
 public:
  InPiece(const ob::SpaceInformationPtr& si, const std::vector<Point>& ring) : ob::StateValidityChecker(si), ring_(ring) {}
  bool isValid(const ob::State* s) const override { return locate_in_polygon(ring_, exact_of(s)) >= 0; }

 private:
  const std::vector<Point>& ring_;
};

/// A motion is valid when its whole segment lies in the piece, tested exactly.
class ExactSegment : public ob::MotionValidator {
 public:
  ExactSegment(const ob::SpaceInformationPtr& si, const std::vector<Point>& ring) : ob::MotionValidator(si), ring_(ring) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return segment_in_polygon(ring_, exact_of(s1), exact_of(s2));
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    if (checkMotion(s1, s2)) return true;
    // Conservative: the last valid state reported is the start of the motion.
    if (last.first) si_->copyState(last.first, s1);
    last.second = 0;
    return false;
  }

 private:
  const std::vector<Point>& ring_;
};

/// The planner, set up for the goal: OMPL 1.5.2's BIT* can prune the start and goal vertices of
/// its solution when there are many goal states, then dereference them (a crash in
/// bestPathFromGoalToStart; ompl/ompl#949, fixed by ompl/ompl#1070 after 1.5.2). Without graph
/// pruning it does not, so it runs without it toward a region.
ob::PlannerPtr make_planner(OmplPlanner p, const ob::SpaceInformationPtr& si, bool region_goal) {
  switch (p) {
    case OmplPlanner::kPrmStar: return std::make_shared<og::PRMstar>(si);
    case OmplPlanner::kLazyPrmStar: return std::make_shared<og::LazyPRMstar>(si);
    case OmplPlanner::kRrtStar: return std::make_shared<og::RRTstar>(si);
    case OmplPlanner::kInformedRrtStar: return std::make_shared<og::InformedRRTstar>(si);
    case OmplPlanner::kBitStar: {
      auto bit = std::make_shared<og::BITstar>(si);
      if (region_goal) bit->setPruning(false);
      return bit;
    }
    case OmplPlanner::kFmtStar: return std::make_shared<og::FMT>(si);
  }
  return nullptr;
}

void seed_once(unsigned seed) {
  static std::once_flag flag;
  std::call_once(flag, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
  });
}

/// A double state for the exact end p of a leg whose other end is `other`: p's double if it
/// lies in the piece, else p moved a little toward `other` (the exact leg leaves p into the
/// piece), the piece's vertex mean or one of its vertices, at the first step (1e-12, 1e-11, ...,
/// 1e-1 of the way) whose point lies in the piece and is joined to p by a segment inside it, so
/// that the exact end can be joined to the planner's path. An end on the piece's boundary can
/// round to a double just outside it; a leg along an edge has no double inside it at all.
std::optional<std::pair<double, double>> inside_double(const std::vector<Point>& ring, const Point& p,
                                                       const Point& other) {
  const double x = p.x.get_d(), y = p.y.get_d();
  if (locate_in_polygon(ring, {Rational(x), Rational(y)}) >= 0 &&
      segment_in_polygon(ring, p, {Rational(x), Rational(y)}))
    return std::pair{x, y};
  double cx = 0, cy = 0;
  for (const Point& q : ring) {
    cx += q.x.get_d() / ring.size();
    cy += q.y.get_d() / ring.size();
  }
  std::vector<std::pair<double, double>> targets = {{other.x.get_d(), other.y.get_d()}, {cx, cy}};
  for (const Point& q : ring) targets.push_back({q.x.get_d(), q.y.get_d()});
  for (const auto& [tx, ty] : targets) {
    double step = 1e-12;
    for (int k = 0; k < 12; ++k, step *= 10) {
      const double nx = x + step * (tx - x), ny = y + step * (ty - y);
      const Point s{Rational(nx), Rational(ny)};
      if (locate_in_polygon(ring, s) >= 0 && segment_in_polygon(ring, p, s)) return std::pair{nx, ny};
    }
  }
  return std::nullopt;
}

/// How many goal states a planner may draw from a star region (PlannerInputStates and the
/// informed samplers draw this many). OMPL's direct informed sampler keeps one ellipse per goal
/// state and warns above 100, so 100 is the most it is meant to handle.
constexpr unsigned kRegionGoalSamples = 100;

/// The goal of a spoke: any point of its star region (a closed polygon inside the piece). A state
/// satisfies it when it lies in the region, tested exactly; outside, its distance to the goal is
/// the floating-point distance to the region's boundary, never below the threshold. Goal states
/// are drawn uniformly in the region, by rejection from its bounding box with OMPL's seeded
/// generator.
class InRegion : public ob::GoalSampleableRegion {
 public:
  InRegion(const ob::SpaceInformationPtr& si, const std::vector<Point>& region)
      : ob::GoalSampleableRegion(si), region_(region), box_(bounding_box(region)) {
    for (const Point& p : region_) d_.push_back(to_double(p));
    setThreshold(std::numeric_limits<double>::min());  // OMPL tests distance < threshold
  }
  double distanceGoal(const ob::State* s) const override {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    const PointD p{v->values[0], v->values[1]};
    if (region_.size() >= 3 && locate_in_polygon(region_, d_, exact_of(s), p) >= 0) return 0;
    const std::size_t m = d_.size(), edges = m >= 3 ? m : m - 1;
    double best = distance(p, d_[0]);
    for (std::size_t i = 0; i < edges; ++i) best = std::min(best, distance_to_segment(d_[i], d_[(i + 1) % m], p));
    return std::max(best, std::numeric_limits<double>::min());
  }
  void sampleGoal(ob::State* s) const override {
    auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    for (int t = 0; t < 10000 && region_.size() >= 3; ++t) {
      const double x = rng_.uniformReal(box_.x0, box_.x1), y = rng_.uniformReal(box_.y0, box_.y1);
      if (locate_in_polygon(region_, d_, {Rational(x), Rational(y)}, {x, y}) >= 0) {
        v->values[0] = x;
        v->values[1] = y;
        return;
      }
    }
    v->values[0] = d_[0].x;  // a region with no area in doubles: its corner (planners test it)
    v->values[1] = d_[0].y;
  }
  unsigned int maxSampleCount() const override { return kRegionGoalSamples; }

 private:
  const std::vector<Point>& region_;
  std::vector<PointD> d_;
  BoxD box_;
  mutable ompl::RNG rng_;  // seeded from OMPL's global seed
};

/// A leg's goal: a point, or any point of a region.
struct LegGoal {
  const Point* point = nullptr;
  const std::vector<Point>* region = nullptr;
};

/// A planning problem in the piece: exact validity and motion checks, path-length objective
/// (with `stop_at_length` as its cost threshold when positive). Null, with the reason in
/// `failure`, when the start (or a point goal) has no double state joined to it inside the piece,
/// or a point leg is shorter than the goal tolerance (too short for a planner on doubles).
std::unique_ptr<og::SimpleSetup> make_setup(const std::vector<Point>& ring, const Point& from, const LegGoal& goal,
                                            double stop_at_length, std::string* failure) {
  const auto start_d = inside_double(ring, from, goal.point ? *goal.point : goal.region->front());
  std::optional<std::pair<double, double>> goal_d;
  if (goal.point) goal_d = inside_double(ring, *goal.point, from);
  if (!start_d || (goal.point && !goal_d)) {
    *failure = "no planning problem on doubles (an end has no double state inside the piece)";
    return nullptr;
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  const auto [x0, y0, x1, y1] = bounding_box(ring);
  bounds.setLow(0, x0);
  bounds.setHigh(0, x1);
  bounds.setLow(1, y0);
  bounds.setHigh(1, y1);
  space->setBounds(bounds);
  auto ss = std::make_unique<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr si = ss->getSpaceInformation();
  ss->setStateValidityChecker(std::make_shared<InPiece>(si, ring));
  si->setMotionValidator(std::make_shared<ExactSegment>(si, ring));
  ob::ScopedState<ob::RealVectorStateSpace> start(space);
  start[0] = start_d->first;
  start[1] = start_d->second;
  if (goal.point) {
    const double tolerance = 1e-9 * std::max(x1 - x0, y1 - y0);
    const auto [gx, gy] = *goal_d;
    if (std::hypot(gx - start[0], gy - start[1]) <= tolerance) {
      *failure = "no planning problem on doubles (the leg is too short)";
      return nullptr;
    }
    ob::ScopedState<ob::RealVectorStateSpace> g(space);
    g[0] = gx;
    g[1] = gy;
    ss->setStartAndGoalStates(start, g, tolerance);
  } else {
    ss->setStartState(start);
    ss->setGoal(std::make_shared<InRegion>(si, *goal.region));
  }
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  if (stop_at_length > 0) objective->setCostThreshold(ob::Cost(stop_at_length));
  ss->getProblemDefinition()->setOptimizationObjective(objective);
  return ss;
}

/// Plans one leg and reads the planner's path back exactly: from `from`, through the planner's
/// states, to the point goal (a region goal ends at the planner's last state, which must lie in
/// the region). The whole path is checked exactly; a leg that fails the check is unsolved.
OmplLeg plan_leg(const std::vector<Point>& ring, const Point& from, const LegGoal& goal, const OmplOptions& options) {
  check_ompl_options(options);
  seed_once(options.seed);
  OmplLeg leg;
  if ((goal.point && from == *goal.point) || (goal.region && locate_in_polygon(*goal.region, from) >= 0)) {
    leg.solved = true;
    leg.path.points = {from};
    return leg;
  }
  const auto t0 = std::chrono::steady_clock::now();  // set-up included, like the exact builder
  std::unique_ptr<og::SimpleSetup> setup = make_setup(ring, from, goal, options.stop_at_length, &leg.failure);
  if (!setup) return leg;
  og::SimpleSetup& ss = *setup;
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  ss.setPlanner(make_planner(options.planner, si, goal.region != nullptr));
  ob::PlannerStatus status;
  try {
    ss.setup();
    if (options.iterations > 0) {
      ob::IterationTerminationCondition iterations(options.iterations);
      status = ss.solve(iterations);
    } else {
      status = ss.solve(options.budget_seconds);
    }
  } catch (const ompl::Exception& e) {  // e.g. a degenerate informed-sampling ellipse
    leg.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    leg.failure = std::string("OMPL: ") + e.what();
    return leg;
  }
  leg.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  leg.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (!leg.solved) {
    leg.failure = "no exact solution within the budget";
    return leg;
  }
  const og::PathGeometric& path = ss.getSolutionPath();
  leg.path.points.push_back(from);
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    const Point p = exact_of(path.getState(k));
    if (p != leg.path.points.back()) leg.path.points.push_back(p);
  }
  if (goal.point && *goal.point != leg.path.points.back()) leg.path.points.push_back(*goal.point);
  if (goal.region && locate_in_polygon(*goal.region, leg.path.points.back()) < 0) {
    leg.solved = false;
    leg.failure = "the planner's path ends outside the star region";
    return leg;
  }
  for (std::size_t k = 0; k + 1 < leg.path.points.size(); ++k) {
    if (!segment_in_polygon(ring, leg.path.points[k], leg.path.points[k + 1])) {
      leg.solved = false;
      leg.failure = "the planner's path, joined to the exact ends, leaves the piece";
      return leg;
    }
    leg.path.length += segment_length(leg.path.points[k], leg.path.points[k + 1]);
  }
  return leg;
}

}  // namespace

void check_ompl_options(const OmplOptions& options) {
  if (options.iterations > 0 && options.planner == OmplPlanner::kPrmStar)
    throw Error("--ompl-iterations does not make prmstar repeat (it checks its roadmap in a second thread); use "
                "--ompl-budget");
}

OmplLeg plan_ompl_leg(const std::vector<Point>& ring, const Point& from, const Point& to, const OmplOptions& options) {
  return plan_leg(ring, from, LegGoal{&to, nullptr}, options);
}

OmplLeg plan_ompl_leg_to_region(const std::vector<Point>& ring, const Point& from, const std::vector<Point>& region,
                                const OmplOptions& options) {
  return plan_leg(ring, from, LegGoal{nullptr, &region}, options);
}

Roadmap build_ompl_roadmap(const std::vector<Point>& ring, const Roadmap& exact, const std::vector<int>& reflex,
                           const std::vector<std::vector<Point>>& star_regions, const OmplOptions& options,
                           int* fallbacks) {
  Roadmap out = exact;
  out.builder = ompl_planner_name(options.planner);
  int kept = 0;
  for (Spoke& s : out.spokes) {
    const auto j = std::find(reflex.begin(), reflex.end(), s.corner) - reflex.begin();
    const OmplLeg leg = plan_ompl_leg_to_region(ring, s.path.points.front(), star_regions.at(j), options);
    if (leg.solved && leg.path.points.size() >= 2) {
      s.path = leg.path;
    } else {
      ++kept;
    }
  }
  if (fallbacks) *fallbacks = kept;
  return out;
}

namespace {

bool write_log(const std::vector<Point>& ring, const Point& from, const LegGoal& goal, double budget_seconds,
               unsigned runs, const std::string& experiment, const std::string& path) {
  seed_once(1);
  std::string failure;
  std::unique_ptr<og::SimpleSetup> ss = make_setup(ring, from, goal, 0, &failure);
  if (!ss) return false;
  ompl::tools::Benchmark bench(*ss, experiment);
  for (OmplPlanner p : all_ompl_planners())
    bench.addPlanner(make_planner(p, ss->getSpaceInformation(), goal.region != nullptr));
  ompl::tools::Benchmark::Request request(budget_seconds, 4096.0, runs, 0.05, false, false, false);
  bench.benchmark(request);
  return bench.saveResultsToFile(path.c_str());
}

}  // namespace

bool write_ompl_benchmark_log(const std::vector<Point>& ring, const Point& from, const Point& to, double budget_seconds,
                              unsigned runs, const std::string& experiment, const std::string& path) {
  return write_log(ring, from, LegGoal{&to, nullptr}, budget_seconds, runs, experiment, path);
}

bool write_ompl_benchmark_log(const std::vector<Point>& ring, const Point& from, const std::vector<Point>& region,
                              double budget_seconds, unsigned runs, const std::string& experiment,
                              const std::string& path) {
  return write_log(ring, from, LegGoal{nullptr, &region}, budget_seconds, runs, experiment, path);
}

OmplPlanner parse_ompl_planner(const std::string& name) {
  for (OmplPlanner p : all_ompl_planners())
    if (ompl_planner_name(p) == name) return p;
  throw Error("unknown roadmap builder '" + name +
              "' (expected exact, prmstar, lazyprmstar, rrtstar, informedrrtstar, bitstar or fmtstar)");
}

std::string ompl_planner_name(OmplPlanner planner) {
  switch (planner) {
    case OmplPlanner::kPrmStar: return "prmstar";
    case OmplPlanner::kLazyPrmStar: return "lazyprmstar";
    case OmplPlanner::kRrtStar: return "rrtstar";
    case OmplPlanner::kInformedRrtStar: return "informedrrtstar";
    case OmplPlanner::kBitStar: return "bitstar";
    case OmplPlanner::kFmtStar: return "fmtstar";
  }
  return "?";
}

const std::vector<OmplPlanner>& all_ompl_planners() {
  static const std::vector<OmplPlanner> all = {OmplPlanner::kPrmStar, OmplPlanner::kLazyPrmStar,
                                               OmplPlanner::kRrtStar, OmplPlanner::kInformedRrtStar,
                                               OmplPlanner::kBitStar, OmplPlanner::kFmtStar};
  return all;
}

}  // namespace guardspeed::roadmap
