// Issue 22: every speed the report calls proved is an upper bound of the exact one. Checked here
// with MPFR (its own square roots, rounded up, 256 bits), sharing nothing with the bounds the
// library computes: for every mobile guard of every test plan, pieces and merged cells, the exact
// max_j d_j / r_j never exceeds the claimed speed_ratio, nor the system's, and guard_speed is at
// least speed_ratio x V_e.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <filesystem>

#include "io/read_polygon.h"
#include "pipeline.h"
#include "report/write_json.h"
#include "strategy/strategy.h"
#include "test_support.h"

namespace guardspeed {
namespace {

/// True when the polyline through `points` is at most `bound` long, decided with MPFR: each
/// segment's length rounded up, summed rounded up, compared with `bound` (a double, exact in MPFR).
bool length_at_most(const std::vector<Point>& points, const mpfr_t bound) {
  mpfr_t total, part, sq;
  mpfr_inits2(256, total, part, sq, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_zero(total, 1);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Rational dx = points[i].x - points[i - 1].x, dy = points[i].y - points[i - 1].y;
    const Rational q = dx * dx + dy * dy;
    mpfr_set_q(sq, q.get_mpq_t(), MPFR_RNDU);
    mpfr_sqrt(part, sq, MPFR_RNDU);
    mpfr_add(total, total, part, MPFR_RNDU);
  }
  const bool ok = mpfr_cmp(total, bound) <= 0;
  mpfr_clears(total, part, sq, static_cast<mpfr_ptr>(nullptr));
  return ok;
}

/// The claim is an upper bound: d_j <= claim x r_j for every spoke j (claim x r_j is exact in
/// 256 bits). Also returns, through `gap`, the largest (d_j / r_j) / claim - 1 seen, in doubles.
void expect_bound(const Roadmap& roadmap, const std::vector<double>& radii, double claim, const std::string& at,
                  int* checked, double* gap) {
  ASSERT_EQ(radii.size(), roadmap.spokes.size()) << at;
  for (std::size_t j = 0; j < radii.size(); ++j) {
    mpfr_t bound;
    mpfr_init2(bound, 256);
    mpfr_set_d(bound, claim, MPFR_RNDN);
    mpfr_mul_d(bound, bound, radii[j], MPFR_RNDN);  // exact: 106 bits
    EXPECT_TRUE(length_at_most(roadmap.spokes[j].path.points, bound))
        << at << " spoke " << j << ": claim " << claim << " is below d_j / r_j";
    mpfr_clear(bound);
    double length = 0;
    for (std::size_t i = 1; i < roadmap.spokes[j].path.points.size(); ++i) {
      const auto& a = roadmap.spokes[j].path.points[i - 1];
      const auto& b = roadmap.spokes[j].path.points[i];
      length += std::hypot(Rational(b.x - a.x).get_d(), Rational(b.y - a.y).get_d());
    }
    *gap = std::max(*gap, length / radii[j] / claim - 1);
    ++*checked;
  }
}

TEST(RigorousSpeeds, EveryClaimedSpeedBoundsTheExactOne) {
  int checked = 0, plans = 0;
  double gap = -1;
  for (const auto& folder : std::filesystem::directory_iterator(GUARDSPEED_DATA_DIR)) {
    if (!folder.is_directory()) continue;
    for (const auto& file : std::filesystem::directory_iterator(folder.path())) {
      const std::string path = file.path().string();
      if (!format_from_extension(path)) continue;  // LICENSE, README.md
      const Report r = solve_file(path, {});
      ++plans;
      double system = 0;
      for (std::size_t k = 0; k < r.mobile.size(); ++k)
        for (const MobilePlan& m : r.mobile[k])
          expect_bound(m.roadmap, m.speed.radii, m.speed.ratio, path + " piece " + std::to_string(k), &checked, &gap);
      for (const GuardCell& c : guard_cells(r)) {
        if (c.kind != GuardKind::kMobile) continue;
        expect_bound(c.roadmap, c.radii, c.speed_ratio, path + " cell of piece " + std::to_string(c.piece), &checked,
                     &gap);
        system = std::max(system, c.speed_ratio);
      }
      EXPECT_GE(r.speed_ratio, system) << path;
      // guard_speed = speed_ratio x V_e, rounded up.
      const double gs = report_to_json(r)["guard_speed"].get<double>();
      EXPECT_GE(Rational(gs), Rational(r.speed_ratio) * Rational(r.evader_speed)) << path;
    }
  }
  EXPECT_GE(plans, 30);
  EXPECT_GT(checked, 100);
  std::printf("rigorous speeds: %d spokes of %d plans checked; largest (d/r in doubles) / claim - 1: %.3g\n", checked,
              plans, gap);
}

}  // namespace
}  // namespace guardspeed
