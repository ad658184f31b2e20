// Scale-free numerics (issue: hostile input): exact copies of shared plans scaled by 1e-300,
// 1e-200 and 1e+200 get the same plan as the plans themselves (the stages work in a frame scaled
// by a power of two; the report maps every coordinate back).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <nlohmann/json.hpp>

#include "error.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"
#include "pipeline.h"
#include "report/write_json.h"
#include "test_support.h"

namespace guardspeed {
namespace {

RawPolygon scaled(const RawPolygon& raw, const Rational& factor) {
  RawPolygon out = raw;
  for (Point& p : out.ring) p = {p.x * factor, p.y * factor};
  for (auto& hole : out.holes)
    for (Point& p : hole) p = {p.x * factor, p.y * factor};
  return out;
}

Rational power_of_ten(int e) {
  mpz_class t;
  mpz_ui_pow_ui(t.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(e)));
  return e >= 0 ? Rational(t) : Rational(mpz_class(1), t);
}

TEST(ScaleFree, ScaledCopiesGetTheSamePlan) {
  for (const std::string f : {"agplib/randsimple-100-1.pol", "agplib/randsimple-200-1.pol", "agplib/min-50-1.pol",
                              "ipa_csv/mapbox-building.csv", "with_holes/gB_simple-simple_25_100v-10h_1.pol"}) {
    const RawPolygon raw = read_polygon(test::data_path(f));
    const Report base = solve_polygon(validate_polygon(raw), {});
    ASSERT_TRUE(base.proved()) << f;
    EXPECT_EQ(base.frame_exponent, 0) << f;
    const nlohmann::json base_json = nlohmann::json::parse(report_to_json(base).dump());
    for (int e : {-300, -200, -20, 200}) {
      const Rational factor = power_of_ten(e);
      // gB_simple's 1073-bit coordinates times 10^-300 need more than the default 2048 bits.
      const Polygon p = validate_polygon(scaled(raw, factor), 4096);
      EXPECT_NE(p.frame_exponent, 0) << f << " at 1e" << e;
      const Report r = solve_polygon(p, {});
      const std::string at = f + " scaled by 1e" + std::to_string(e);
      EXPECT_TRUE(r.proved()) << at;
      EXPECT_EQ(r.guards_total, base.guards_total) << at;
      EXPECT_EQ(r.partition_guards_total, base.partition_guards_total) << at;
      EXPECT_EQ(r.paper_guards_total, base.paper_guards_total) << at;
      EXPECT_EQ(r.cells.size(), base.cells.size()) << at;
      EXPECT_NEAR(r.speed_ratio, base.speed_ratio, 1e-9 * (1 + base.speed_ratio)) << at;
      EXPECT_NEAR(r.paper_speed_ratio, base.paper_speed_ratio, 1e-9 * (1 + base.paper_speed_ratio)) << at;
      for (std::size_t k = 0; k < base.plans.size(); ++k) EXPECT_EQ(r.plans[k].plan, base.plans[k].plan) << at;
      // The report is in the input's coordinates: the base report's times the factor.
      const nlohmann::json j = nlohmann::json::parse(report_to_json(r).dump());
      const double scale = std::pow(10.0, e);
      ASSERT_EQ(j["polygon"].size(), base_json["polygon"].size()) << at;
      for (std::size_t i = 0; i < j["polygon"].size(); ++i)
        for (int c = 0; c < 2; ++c) {
          const double want = base_json["polygon"][i][c].get<double>() * scale, got = j["polygon"][i][c].get<double>();
          EXPECT_NEAR(got, want, 1e-14 * std::fabs(want) + 1e-300 * scale) << at;
        }
      // The pieces' plans, the guard count and the system speed are the same; the merge may pick
      // another set of cells of the same size where floating-point searches (a kernel point, a
      // zone scale) break a tie otherwise on other roundings (randsimple-200-1 at 1e-200 does).
      int same_cells = 0;
      for (std::size_t i = 0; i < r.cells.size() && i < base.cells.size(); ++i)
        same_cells += r.cells[i].pieces == base.cells[i].pieces;
      EXPECT_GE(same_cells, static_cast<int>(base.cells.size()) - 8) << at;
    }
  }
}

// The streamed report (issue 24) is report_to_json's text byte for byte: a plain plan, one with
// holes (renumbered indices), a scaled one (coordinates mapped back), a static cover; and the
// summary and cells reports hold the same head with their lists left out.
TEST(ScaleFree, StreamedReportsAreTheTreeReportsByteForByte) {
  struct Case {
    std::string file;
    int scale;
    bool cover;
  };
  for (const Case& c : {Case{"agplib/randsimple-200-1.pol", 0, false}, Case{"agplib/min-50-1.pol", -200, false},
                        Case{"with_holes/gB_simple-simple_25_100v-10h_1.pol", 0, false},
                        Case{"agplib/randsimple-100-1.pol", 0, true}}) {
    const RawPolygon raw = read_polygon(test::data_path(c.file));
    const Polygon p = c.scale ? validate_polygon(scaled(raw, power_of_ten(c.scale)), 4096) : validate_polygon(raw);
    SolveOptions o;
    if (c.cover) o.plan = PlanChoice::kCover;
    const Report r = solve_polygon(p, o);
    std::ostringstream streamed;
    write_json(r, streamed);
    EXPECT_EQ(streamed.str(), report_to_json(r).dump(1) + "\n") << c.file;
    const nlohmann::json full = nlohmann::json::parse(streamed.str());
    for (const ReportDetail d : {ReportDetail::kCells, ReportDetail::kSummary}) {
      std::ostringstream less;
      write_json(r, less, d);
      nlohmann::json j = nlohmann::json::parse(less.str());
      EXPECT_EQ(j["detail"], d == ReportDetail::kCells ? "cells" : "summary") << c.file;
      EXPECT_EQ(j["counts"]["pieces"], full["pieces"].size()) << c.file;
      EXPECT_FALSE(j.contains("pieces")) << c.file;
      EXPECT_EQ(j.contains("cells"), d == ReportDetail::kCells && full.contains("cells")) << c.file;
      EXPECT_EQ(j.contains("polygon"), d == ReportDetail::kCells) << c.file;
      for (const char* key : {"guards_total", "speed_ratio", "guard_speed", "verification", "bounds", "input"})
        EXPECT_EQ(j[key], full[key]) << c.file << " " << key;
      EXPECT_LT(less.str().size(), streamed.str().size()) << c.file;
    }
  }
}

TEST(ScaleFree, PlansBeyondTheDoublesAreRefusedNamingTheLimit) {
  const auto message = [](const std::string& wkt) {
    try {
      validate_polygon(parse_polygon_text(wkt, InputFormat::kWkt, "plan"));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("POLYGON((0 0, 1e-330 0, 0 1e-330))").find("span of at least 1e-300"), std::string::npos);
  EXPECT_NE(message("POLYGON((0 0, 1e301 0, 0 1e301))").find("absurd coordinate"), std::string::npos);
  EXPECT_NE(message("POLYGON((1e20 0, 100000000000000000001 0, 1e20 1))").find("at most 1e15 times its span"),
            std::string::npos);
  EXPECT_EQ(message("POLYGON((0 0, 1e-290 0, 0 1e-290))"), "");
  EXPECT_EQ(message("POLYGON((0 0, 1e290 0, 0 1e290))"), "");
}

}  // namespace
}  // namespace guardspeed
