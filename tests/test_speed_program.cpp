// The speed program (model §5): closed form against Ipopt and NLopt.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline.h"
#include "speed_program.h"
#include "test_support.h"

namespace guardspeed {
namespace {

using solvers::SolverKind;
using solvers::SolveStatus;
using solvers::SpeedProgram;

const SolverKind kAll[] = {SolverKind::kClosedForm, SolverKind::kIpopt, SolverKind::kNloptSlsqp,
                           SolverKind::kNloptCobyla, SolverKind::kNloptCcsaq, SolverKind::kNloptAuglag};
// The solvers that also report 'optimal' on every program. CCSAQ agrees as closely, but on a few
// programs ends a hair (below 1e-6 relative) outside a pair constraint; guardspeed flags that.
const SolverKind kExact[] = {SolverKind::kClosedForm, SolverKind::kIpopt, SolverKind::kNloptSlsqp,
                             SolverKind::kNloptCobyla, SolverKind::kNloptAuglag};

/// The largest relative amount by which radii break a constraint of the program (0 if none).
double worst_violation(const SpeedProgram& p, const std::vector<double>& r) {
  double v = 0;
  for (int j = 0; j < p.size(); ++j) v = std::max(v, (r[j] - p.clearance[j]) / p.clearance[j]);
  for (const auto& q : p.pairs) v = std::max(v, (r[q.j] + r[q.k] - q.o) / q.o);
  return v;
}

SpeedProgram septagon(double d1, double d2, double o12, double o13, double o23, double ve) {
  SpeedProgram p;
  p.d = {d1, d2};
  p.clearance = {o12, o13};  // r1 <= o12, r2 <= o13, as docs/model.md states the three-spoke case
  p.pairs = {{0, 1, o23}};
  p.corners = {1, 2};
  p.evader_speed = ve;
  return p;
}

TEST(SpeedProgram, SeptagonTableThroughEverySolver) {
  struct Row {
    double d1, d2, o12, o13, o23, ve, speed;
    const char* binding;
  };
  const Row rows[] = {{3, 4, 6, 10, 20, 1, 0.5, "r1<=clearance1"},
                      {3, 4, 10, 5, 20, 1, 0.8, "r2<=clearance2"},
                      {3, 4, 10, 10, 7, 1, 1.0, "r1+r2<=o12"},
                      {2, 2, 4, 4, 8, 1, 0.5, nullptr},
                      {5, 1, 4, 1, 5, 2, 2.5, "r1<=clearance1"}};
  for (const Row& row : rows) {
    const SpeedProgram p = septagon(row.d1, row.d2, row.o12, row.o13, row.o23, row.ve);
    for (SolverKind k : kAll) {
      const auto s = solvers::solve_speed(p, k);
      EXPECT_NEAR(s.guard_speed(p.evader_speed), row.speed, 1e-6 * row.speed) << solvers::solver_name(k);
      EXPECT_NE(s.status, SolveStatus::kConstraintViolated) << solvers::solver_name(k) << " " << s.message;
      EXPECT_EQ(solvers::constraint_violation(p, s.radii), "") << solvers::solver_name(k);
    }
    const auto exact = solvers::solve_closed_form(p);
    if (row.binding) {
      EXPECT_NE(std::find(exact.binding.begin(), exact.binding.end(), row.binding), exact.binding.end())
          << row.binding;
    } else {
      EXPECT_EQ(exact.binding.size(), 3u);  // all three are tight
    }
  }
}

TEST(SpeedProgram, ConstraintViolationsAreDetected) {
  const SpeedProgram p = septagon(3, 4, 6, 10, 20, 1);
  EXPECT_EQ(solvers::constraint_violation(p, {6, 8}), "");
  EXPECT_NE(solvers::constraint_violation(p, {6.001, 8}), "");
  EXPECT_NE(solvers::constraint_violation(p, {6, 14.5}), "");  // r1 + r2 > 20
  EXPECT_NE(solvers::constraint_violation(p, {0, 1}), "");
  EXPECT_NE(solvers::constraint_violation(p, {std::nan(""), 1}), "");
}

TEST(SpeedProgram, NoSpokeMeansNoSpeed) {
  const SpeedProgram empty;
  for (SolverKind k : kAll) EXPECT_EQ(solvers::solve_speed(empty, k).ratio, 0.0);
}

TEST(SpeedProgram, CornerDistancesGiveTheSameProgram) {
  // Every mobile piece's program, and the programs of its spokes taken one fewer at a time (as
  // candidate roadmaps have fewer spokes), built with the distances computed once: the same
  // numbers, bit for bit.
  int programs = 0;
  for (const char* file : {"agplib/randsimple-500-1.pol", "agplib/randsimple-1000-1.pol", "ipa_csv/skimage-horse.csv",
                           "agplib/randsimple-2500-1.pol"}) {
    const Report r = solve_file(test::data_path(file), test::paper_plan());
    for (std::size_t k = 0; k < r.mobile.size(); ++k)
      for (const MobilePlan& m : r.mobile[k]) {
        const std::vector<int>& reflex =
            r.plans[k].parts.empty() ? r.plans[k].geometry.reflex : r.plans[k].parts.at(m.part).geometry.reflex;
        const solvers::CornerDistances corners(r.polygon.vertices, reflex);
        Roadmap rm = m.roadmap;
        while (true) {
          const SpeedProgram a = solvers::make_speed_program(r.polygon.vertices, reflex, rm, r.evader_speed);
          const SpeedProgram b = solvers::make_speed_program(corners, rm, r.evader_speed);
          EXPECT_EQ(a.d, b.d) << file;
          EXPECT_EQ(a.corners, b.corners) << file;
          EXPECT_EQ(a.clearance, b.clearance) << file;
          ASSERT_EQ(a.pairs.size(), b.pairs.size()) << file;
          for (std::size_t i = 0; i < a.pairs.size(); ++i) {
            EXPECT_EQ(a.pairs[i].j, b.pairs[i].j) << file;
            EXPECT_EQ(a.pairs[i].k, b.pairs[i].k) << file;
            EXPECT_EQ(a.pairs[i].o, b.pairs[i].o) << file;
          }
          ++programs;
          if (rm.spokes.empty()) break;
          rm.spokes.pop_back();
        }
      }
  }
  EXPECT_GT(programs, 40);
}

TEST(SpeedProgram, SolversAgreeOnEveryMobilePieceOfEverySharedPolygon) {
  int programs = 0, ccsaq_flagged = 0;
  for (const std::string& file : test::shared_simple_polygons()) {
    const Report r = solve_file(test::data_path(file), test::paper_plan());
    for (const auto& mobiles : r.mobile)
      for (const MobilePlan& m : mobiles) {
        ++programs;
        const double exact = m.closed_form_ratio;
        for (SolverKind k : kExact) {
          const auto s = solvers::solve_speed(m.program, k);
          EXPECT_EQ(s.status, SolveStatus::kOptimal) << file << " " << solvers::solver_name(k) << " " << s.message;
          EXPECT_NEAR(s.ratio, exact, 1e-6 * exact) << file << " " << solvers::solver_name(k);
        }
        const auto c = solvers::solve_speed(m.program, SolverKind::kNloptCcsaq);
        EXPECT_NEAR(c.ratio, exact, 1e-6 * exact) << file << " ccsaq";
        EXPECT_TRUE(c.status == SolveStatus::kOptimal || c.status == SolveStatus::kConstraintViolated)
            << file << " ccsaq " << solvers::status_name(c.status) << " " << c.message;
        if (c.status == SolveStatus::kOptimal) {
          EXPECT_GE(c.ratio, exact * (1 - 1e-9)) << file << ": a feasible point cannot beat the optimum";
        } else {
          ++ccsaq_flagged;
          EXPECT_GT(worst_violation(m.program, c.radii), 1e-9) << file << ": flagged, so it breaks one";
          EXPECT_LT(worst_violation(m.program, c.radii), 1e-6) << file << ": but only by round-off";
        }
      }
    if (HasFailure()) return;
  }
  EXPECT_GT(programs, 100);
  EXPECT_LE(ccsaq_flagged, programs / 20);
}

}  // namespace
}  // namespace guardspeed
