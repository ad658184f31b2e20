// The only translation unit that includes OMPL.
#include "ompl_roadmap.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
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

#include <chrono>
#include <cmath>
#include <optional>
#include <mutex>

#include "error.h"
#include "exact_geometry.h"
#include "geodesic.h"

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

ob::PlannerPtr make_planner(OmplPlanner p, const ob::SpaceInformationPtr& si) {
  switch (p) {
    case OmplPlanner::kPrmStar: return std::make_shared<og::PRMstar>(si);
    case OmplPlanner::kLazyPrmStar: return std::make_shared<og::LazyPRMstar>(si);
    case OmplPlanner::kRrtStar: return std::make_shared<og::RRTstar>(si);
    case OmplPlanner::kInformedRrtStar: return std::make_shared<og::InformedRRTstar>(si);
    case OmplPlanner::kBitStar: return std::make_shared<og::BITstar>(si);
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

/// A planning problem in the piece: exact validity and motion checks, path-length objective.
/// Null when an end has no double state joined to it inside the piece, or the two states are
/// closer than the goal tolerance (too short a leg for a planner on doubles).
std::unique_ptr<og::SimpleSetup> make_setup(const std::vector<Point>& ring, const Point& from, const Point& to) {
  const auto start_d = inside_double(ring, from, to), goal_d = inside_double(ring, to, from);
  if (!start_d || !goal_d) return nullptr;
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
  const double tolerance = 1e-9 * std::max(x1 - x0, y1 - y0);
  const auto [sx, sy] = *start_d;
  const auto [gx, gy] = *goal_d;
  if (std::hypot(gx - sx, gy - sy) <= tolerance) return nullptr;
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = sx;
  start[1] = sy;
  goal[0] = gx;
  goal[1] = gy;
  ss->setStartAndGoalStates(start, goal, tolerance);
  ss->getProblemDefinition()->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  return ss;
}

}  // namespace

OmplLeg plan_ompl_leg(const std::vector<Point>& ring, const Point& from, const Point& to, const OmplOptions& options) {
  seed_once(options.seed);
  OmplLeg leg;
  if (from == to) {
    leg.solved = true;
    leg.path.points = {from};
    return leg;
  }
  const auto t0 = std::chrono::steady_clock::now();  // set-up included, like the exact builder
  std::unique_ptr<og::SimpleSetup> setup = make_setup(ring, from, to);
  if (!setup) {
    leg.failure = "no planning problem on doubles (an end has no double state inside the piece, or the leg is too short)";
    return leg;
  }
  og::SimpleSetup& ss = *setup;
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  ss.setPlanner(make_planner(options.planner, si));
  ob::PlannerStatus status;
  try {
    ss.setup();
    status = ss.solve(options.budget_seconds);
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
  // The planner's end states are doubles near from and to: join the exact ends to them, and
  // check the whole path exactly (a leg that fails the check counts as unsolved).
  leg.path.points.push_back(from);
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    const Point p = exact_of(path.getState(k));
    if (p != leg.path.points.back()) leg.path.points.push_back(p);
  }
  if (to != leg.path.points.back()) leg.path.points.push_back(to);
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

Roadmap build_ompl_roadmap(const std::vector<Point>& ring, const Roadmap& exact, const OmplOptions& options,
                           int* fallbacks) {
  Roadmap out = exact;
  out.builder = ompl_planner_name(options.planner);
  int kept = 0;
  for (Spoke& s : out.spokes) {
    const OmplLeg leg = plan_ompl_leg(ring, s.path.points.front(), s.path.points.back(), options);
    if (leg.solved) {
      s.path = leg.path;
    } else {
      ++kept;
    }
  }
  if (fallbacks) *fallbacks = kept;
  return out;
}

bool write_ompl_benchmark_log(const std::vector<Point>& ring, const Point& from, const Point& to, double budget_seconds,
                              unsigned runs, const std::string& experiment, const std::string& path) {
  seed_once(1);
  std::unique_ptr<og::SimpleSetup> ss = make_setup(ring, from, to);
  if (!ss) return false;
  ompl::tools::Benchmark bench(*ss, experiment);
  for (OmplPlanner p : all_ompl_planners()) bench.addPlanner(make_planner(p, ss->getSpaceInformation()));
  ompl::tools::Benchmark::Request request(budget_seconds, 4096.0, runs, 0.05, false, false, false);
  bench.benchmark(request);
  return bench.saveResultsToFile(path.c_str());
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
