// Reading every format exactly.
#include <gtest/gtest.h>

#include <fstream>

#include "error.h"
#include "geometry/exact_geometry.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"
#include "test_support.h"

namespace guardspeed {
namespace {

using test::data_path;

Polygon parse(const std::string& text, InputFormat format) {
  return validate_polygon(parse_polygon_text(text, format, "inline"));
}

// The unit square, counter-clockwise from (0,0), in every format.
void expect_unit_square(const Polygon& p) {
  ASSERT_EQ(p.size(), 4);
  EXPECT_EQ(p.vertices[0], (Point{0, 0}));
  EXPECT_EQ(p.vertices[2], (Point{1, 1}));
  EXPECT_EQ(twice_signed_area(p.vertices), 2);
}

TEST(ReadPolygon, EveryFormatReadsTheSameSquare) {
  expect_unit_square(parse("4 0/1 0/1 1/1 0/1 1/1 1/1 0/1 1/1", InputFormat::kPol));
  expect_unit_square(parse("4 0.0 0.0 1.0 0.0 1.0 1.0 0.0 1.0\n", InputFormat::kPoly));
  expect_unit_square(parse("POLYGON ((0 0, 1 0, 1 1, 0 1, 0 0))", InputFormat::kWkt));
  expect_unit_square(parse(R"({"type":"Polygon","coordinates":[[[0,0],[1,0],[1,1],[0,1],[0,0]]]})",
                           InputFormat::kGeoJson));
  expect_unit_square(parse(
      R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{},
          "geometry":{"type":"Polygon","coordinates":[[[0,0],[1,0],[1,1],[0,1]]]}}]})",
      InputFormat::kGeoJson));
  // CSV has y down: (0,0),(0,1),(1,1),(1,0) on screen is counter-clockwise in y-up.
  const Polygon csv = parse("0,0,0,1,1,1,1,0", InputFormat::kCsv);
  EXPECT_EQ(csv.size(), 4);
  EXPECT_EQ(twice_signed_area(csv.vertices), 2);
  const std::string graphml = R"(<?xml version="1.0"?>
<graphml><key id="d0" for="node" attr.name="vertex-coordinate-x"/><key id="d1" for="node" attr.name="vertex-coordinate-y"/>
<graph edgedefault="undirected">
<node id="a"><data key="d0">0.0</data><data key="d1">0.0</data></node>
<node id="c"><data key="d0">1.0</data><data key="d1">1.0</data></node>
<node id="b"><data key="d0">1.0</data><data key="d1">0.0</data></node>
<node id="d"><data key="d0">0.0</data><data key="d1">1.0</data></node>
<edge source="c" target="d"/><edge source="a" target="b"/><edge source="d" target="a"/><edge source="b" target="c"/>
</graph></graphml>)";
  expect_unit_square(parse(graphml, InputFormat::kGraphml));
}

TEST(ReadPolygon, DecimalsAreExactRationals) {
  const Polygon p = parse("POLYGON((0 0, 1.946 0, 1.946 0.1, 0 1e-1))", InputFormat::kWkt);
  EXPECT_EQ(p.vertices[1].x, Rational(973, 500));
  EXPECT_EQ(p.vertices[2].y, Rational(1, 10));
  EXPECT_EQ(p.vertices[3].y, Rational(1, 10));
  const Polygon g = parse(R"({"type":"Polygon","coordinates":[[[0,0],[0.1,0],[0.1,0.3]]]})",
                          InputFormat::kGeoJson);
  EXPECT_EQ(g.vertices[2].y, Rational(3, 10));  // not the double nearest 0.3
}

TEST(ReadPolygon, AgplibRationalsWiderThan64BitsAreExact) {
  const RawPolygon raw = read_polygon(data_path("agplib/randsimple-20-1.pol"));
  ASSERT_EQ(raw.ring.size(), 20u);
  EXPECT_EQ(raw.ring[0].x, Rational(mpz_class("3592015683"), mpz_class("1073741824")));
  const RawPolygon big = read_polygon(data_path("agplib/randsimple-2500-1.pol"));
  ASSERT_EQ(big.ring.size(), 2500u);
  bool some_not_double = false;
  for (const Point& p : big.ring) some_not_double |= Rational(p.x.get_d()) != p.x;
  EXPECT_TRUE(some_not_double) << "randsimple-2500 has coordinates that a double cannot hold";
}

TEST(ReadPolygon, SharedFilesHaveTheirVertexCounts) {
  // Counts from tests/data/polygons/SOURCES.md.
  const std::vector<std::pair<std::string, int>> expected = {
      {"agplib/min-8-1.pol", 8},          {"agplib/randsimple-1000-1.pol", 1000},
      {"agplib/StSerninH.pol", 232},      {"ipa_csv/mapbox-building.csv", 15},
      {"ipa_csv/mei-5.csv", 279},         {"office_like/simple_40_1.graphml.xz", 44},
      {"office_like/simple_1600_1.graphml.xz", 1604}, {"sbd_cgal_poly/srpg_octa0000015.poly", 16},
      {"sbd_cgal_poly/srpg_iso0000245.poly", 246}};
  for (const auto& [file, n] : expected)
    EXPECT_EQ(test::load(data_path(file)).size(), n) << file;
}

TEST(ReadPolygon, EveryShared_SimplePolygonReadsAndIsCounterClockwise) {
  for (const std::string& file : test::shared_simple_polygons()) {
    const Polygon p = test::load(data_path(file));
    EXPECT_GT(twice_signed_area(p.vertices), 0) << file;
  }
}

TEST(ReadPolygon, ClockwiseInputIsReversedAndClosingVertexDropped) {
  const Polygon p = parse("POLYGON((0 0, 0 1, 1 1, 1 0, 0 0))", InputFormat::kWkt);
  EXPECT_TRUE(p.reversed);
  EXPECT_EQ(p.size(), 4);
  EXPECT_GT(twice_signed_area(p.vertices), 0);
  EXPECT_EQ(p.input_index(0), 3);
}

TEST(ReadPolygon, CollinearVerticesAreKept) {
  const Polygon p = parse("POLYGON((0 0, 1 0, 2 0, 2 2, 0 2))", InputFormat::kWkt);
  EXPECT_EQ(p.size(), 5);
}

TEST(ReadPolygon, FormatFromExtension) {
  EXPECT_EQ(format_from_extension("a/b.graphml.xz"), InputFormat::kGraphml);
  EXPECT_EQ(format_from_extension("x.POL"), InputFormat::kPol);
  EXPECT_EQ(format_from_extension("x.geojson"), InputFormat::kGeoJson);
  EXPECT_FALSE(format_from_extension("x.shp").has_value());
  EXPECT_THROW(parse_format_name("shp"), Error);
}

}  // namespace
}  // namespace guardspeed
