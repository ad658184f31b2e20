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
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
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

/// The double nearest p, moved toward the piece's vertex mean until it lies in the piece
/// exactly (a hub or spoke end on the boundary can round to a point just outside).
std::pair<double, double> inside_double(const std::vector<Point>& ring, const Point& p) {
  double cx = 0, cy = 0;
  for (const Point& q : ring) {
    cx += q.x.get_d() / ring.size();
    cy += q.y.get_d() / ring.size();
  }
  const double x = p.x.get_d(), y = p.y.get_d();
  for (double step = 0; step < 1; step = step == 0 ? 1e-12 : step * 10) {
    const double nx = x + step * (cx - x), ny = y + step * (cy - y);
    if (locate_in_polygon(ring, {Rational(nx), Rational(ny)}) >= 0) return {nx, ny};
  }
  return {cx, cy};
}

/// A planning problem in the piece: exact validity and motion checks, path-length objective.
std::unique_ptr<og::SimpleSetup> make_setup(const std::vector<Point>& ring, const Point& from, const Point& to) {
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
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  const auto [sx, sy] = inside_double(ring, from);
  const auto [gx, gy] = inside_double(ring, to);
  start[0] = sx;
  start[1] = sy;
  goal[0] = gx;
  goal[1] = gy;
  ss->setStartAndGoalStates(start, goal, 1e-9 * std::max(x1 - x0, y1 - y0));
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
  og::SimpleSetup& ss = *setup;
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  ss.setPlanner(make_planner(options.planner, si));
  ss.setup();
  const ob::PlannerStatus status = ss.solve(options.budget_seconds);
  leg.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  leg.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (!leg.solved) return leg;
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
