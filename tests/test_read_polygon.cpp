// Reading every format exactly.
#include <gtest/gtest.h>

#include <fstream>

#include "error.h"
#include "geometry/exact_geometry.h"
#include "io/nest_outlines.h"
#include "io/read_gdal.h"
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
  EXPECT_EQ(format_from_extension("x.shp"), InputFormat::kGdal);  // GIS formats: through GDAL
  EXPECT_EQ(format_from_extension("x.GPKG"), InputFormat::kGdal);
  EXPECT_EQ(format_from_extension("plan.dxf"), InputFormat::kGdal);
  EXPECT_FALSE(format_from_extension("x.gpkg.xz").has_value());  // GDAL reads no .xz
  EXPECT_FALSE(format_from_extension("x.dwg").has_value());
  EXPECT_THROW(parse_format_name("shp"), Error);
  EXPECT_EQ(parse_format_name("gdal"), InputFormat::kGdal);
}


std::vector<Point> ring_of(std::initializer_list<std::pair<int, int>> pts) {
  std::vector<Point> r;
  for (auto [x, y] : pts) r.push_back({Rational(x), Rational(y)});
  return r;
}

TEST(ReadPlans, FeatureCollectionsAndMultiPolygonsAreOnePlanPerPolygon) {
  const std::string fc = R"({"type":"FeatureCollection","features":[
    {"type":"Feature","id":"hall","properties":{"no":7},"geometry":{"type":"Polygon","coordinates":[[[0,0],[4,0],[0,4],[0,0]]]}},
    {"type":"Feature","properties":{"no":8},"geometry":{"type":"MultiPolygon","coordinates":[
      [[[10,0],[14,0],[10,4],[10,0]]],[[[20,0],[24,0],[20,4],[20,0]],[[21,1],[21,2],[22,1],[21,1]]]]}}]})";
  std::vector<RawPolygon> plans = parse_plans_text(fc, InputFormat::kGeoJson, "fc");
  ASSERT_EQ(plans.size(), 3u);
  EXPECT_EQ(plans[0].name, "hall");
  EXPECT_EQ(plans[1].name, "1.1");  // no id: its place in the collection, then the part
  EXPECT_EQ(plans[2].name, "1.2");
  EXPECT_EQ(plans[2].holes.size(), 1u);
  EXPECT_EQ(plans[1].ring[1], Point(14, 0));
  plans = parse_plans_text(fc, InputFormat::kGeoJson, "fc", {"", "", "no", ""});
  EXPECT_EQ(plans[0].name, "7");
  EXPECT_EQ(plans[2].name, "8.2");
  plans = parse_plans_text(fc, InputFormat::kGeoJson, "fc", {"", "8", "no", ""});  // both parts of 8
  ASSERT_EQ(plans.size(), 2u);
  EXPECT_EQ(parse_plans_text(fc, InputFormat::kGeoJson, "fc", {"", "8.1", "no", ""}).size(), 1u);
  EXPECT_THROW(parse_plans_text(fc, InputFormat::kGeoJson, "fc", {"", "9", "no", ""}), Error);
  EXPECT_THROW(parse_plans_text(fc, InputFormat::kGeoJson, "fc", {"", "", "height", ""}), Error);
  EXPECT_THROW(parse_plans_text(fc, InputFormat::kGeoJson, "fc", {"rooms", "", "", ""}), Error);  // no layers
  // One plan only where one is asked for, saying how to pick it.
  try {
    (void)parse_polygon_text(fc, InputFormat::kGeoJson, "fc");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fc: holds 3 plans (hall, 1.1, 1.2)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--feature"), std::string::npos);
  }
  // WKT MULTIPOLYGON: parts 1, 2, ...; a one-part MULTIPOLYGON is its polygon.
  plans = parse_plans_text("MULTIPOLYGON(((0 0, 4 0, 0 4, 0 0)), ((9 0, 12 0, 9 3, 9 0), (9.5 0.5, 10 0.5, 9.5 1, 9.5 0.5)))",
                           InputFormat::kWkt, "w");
  ASSERT_EQ(plans.size(), 2u);
  EXPECT_EQ(plans[1].name, "2");
  EXPECT_EQ(plans[1].holes.size(), 1u);
  EXPECT_EQ(parse_plans_text("MULTIPOLYGON(((0 0, 4 0, 0 4, 0 0)))", InputFormat::kWkt, "w")[0].name, "");
  // Names must be unique.
  EXPECT_THROW(parse_plans_text(R"({"type":"FeatureCollection","features":[
    {"type":"Feature","id":1,"properties":{},"geometry":{"type":"Polygon","coordinates":[[[0,0],[4,0],[0,4],[0,0]]]}},
    {"type":"Feature","id":1,"properties":{},"geometry":{"type":"Polygon","coordinates":[[[9,0],[14,0],[9,4],[9,0]]]}}]})",
                                InputFormat::kGeoJson, "dup"),
               Error);
}

TEST(ReadPlans, GeoJsonCrsGivesTheUnitsAndGeographicIsRefused) {
  const std::string square = R"("features":[{"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":[[[0,0],[4,0],[0,4],[0,0]]]}}]})";
  const RawPolygon metres = parse_polygon_text(
      R"({"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::25832"}},)" + square,
      InputFormat::kGeoJson, "m");
  EXPECT_EQ(metres.crs, "EPSG:25832");
  EXPECT_EQ(metres.units, "m");
  try {
    (void)parse_polygon_text(
        R"({"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:OGC:1.3:CRS84"}},)" + square,
        InputFormat::kGeoJson, "deg");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("deg: the coordinates are in a geographic CRS"), std::string::npos) << e.what();
  }
}

TEST(ReadPlans, TheBuiltinCrsTableAgreesWithGdal) {
#ifndef GUARDSPEED_HAVE_GDAL
  GTEST_SKIP() << "built without GDAL";
#endif
  ASSERT_TRUE(gdal_available()) << "built with GDAL, but its plugin is not found";
  const std::vector<std::string> codes = builtin_crs_codes();
  EXPECT_GT(codes.size(), 200u);
  for (const std::string& code : codes) {
    const std::optional<CrsFacts> mine = builtin_crs_facts(code), gdal = gdal_crs_facts(code);
    ASSERT_TRUE(mine && gdal) << code;
    EXPECT_EQ(mine->geographic, gdal->geographic) << code;
    EXPECT_EQ(mine->units, gdal->units) << code;
  }
  EXPECT_FALSE(builtin_crs_facts("EPSG:2227"));  // California zone 3 (US feet): GDAL's database
  EXPECT_EQ(crs_facts("EPSG:2227").units, "ft");
}

TEST(NestOutlines, OutlinesNestIntoPlansWithHolesAndIslands) {
  // A building with a courtyard holding an island, and a second building apart.
  std::vector<Outline> outlines{{"court", ring_of({{2, 2}, {8, 2}, {8, 8}, {2, 8}})},
                                {"hall", ring_of({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}})},
                                {"shed", ring_of({{20, 0}, {24, 0}, {24, 3}})},
                                {"island", ring_of({{4, 4}, {6, 4}, {6, 6}, {4, 6}})}};
  const std::vector<RawPolygon> plans = nest_outlines(outlines, "d.dxf");
  ASSERT_EQ(plans.size(), 3u);
  EXPECT_EQ(plans[0].name, "hall");
  ASSERT_EQ(plans[0].holes.size(), 1u);
  EXPECT_EQ(plans[0].holes[0], outlines[0].ring);
  EXPECT_EQ(plans[0].ring.size(), 4u);  // the repeated closing vertex dropped
  EXPECT_EQ(plans[1].name, "shed");
  EXPECT_TRUE(plans[1].holes.empty());
  EXPECT_EQ(plans[2].name, "island");
  // Crossing or touching outlines are overlapping rooms: refused, naming both.
  for (const auto& other : {ring_of({{5, 5}, {15, 5}, {15, 15}, {5, 15}}),       // a corner inside
                            ring_of({{-2, 4}, {12, 4}, {12, 6}, {-2, 6}}),       // crossing, no vertex inside
                            ring_of({{10, 2}, {14, 2}, {14, 4}, {10, 4}})}) {    // touching along a wall
    try {
      (void)nest_outlines({{"a", ring_of({{0, 0}, {10, 0}, {10, 10}, {0, 10}})}, {"b", other}}, "d.dxf");
      ADD_FAILURE();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("d.dxf: outlines b and a cross or touch (overlapping rooms)"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(nest_outlines({{"a", ring_of({{0, 0}, {1, 0}, {0, 0}})}}, "d.dxf"), Error);
}
}  // namespace
}  // namespace guardspeed
