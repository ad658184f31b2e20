// Every kind of bad input gets an Error whose one-line message names the file and the problem.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "error.h"
#include "geometry/triangulate.h"
#include "geometry/exact_geometry.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"
#include "pipeline.h"
#include "test_support.h"

namespace guardspeed {
namespace {

/// Parses, validates and triangulates; returns the error message ("" if none).
std::string error_of(const std::string& text, InputFormat format) {
  try {
    Polygon p = validate_polygon(parse_polygon_text(text, format, "plan.txt"));
    triangulate_polygon(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string file_error(const std::string& path) {
  try {
    validate_polygon(read_polygon(path));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_ERROR(text, format, fragment)                                     \
  do {                                                                          \
    const std::string msg = error_of(text, format);                             \
    EXPECT_NE(msg.find(fragment), std::string::npos) << "message: '" << msg << "'"; \
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;        \
    EXPECT_EQ(msg.rfind("plan.txt: ", 0), 0u) << "names the file: " << msg;      \
  } while (0)

class BadFile : public ::testing::Test {
 protected:
  std::filesystem::path dir_ = std::filesystem::temp_directory_path() /
                               ("guardspeed-bad-" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& content) {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
};

TEST_F(BadFile, MissingFile) {
  EXPECT_NE(file_error((dir_ / "nope.pol").string()).find("cannot open"), std::string::npos);
}
TEST_F(BadFile, EmptyFile) {
  EXPECT_NE(file_error(write("e.pol", "")).find("empty file"), std::string::npos);
  EXPECT_NE(file_error(write("w.wkt", "  \n")).find("empty file"), std::string::npos);
}
TEST_F(BadFile, Directory) {
  std::filesystem::create_directories(dir_ / "d.pol");
  EXPECT_NE(file_error((dir_ / "d.pol").string()).find("is a directory"), std::string::npos);
}
TEST_F(BadFile, UnknownFormat) {
  EXPECT_NE(file_error(write("plan.dwg", "x")).find("unknown format"), std::string::npos);
}
TEST_F(BadFile, BinaryData) {
  EXPECT_NE(file_error(write("b.pol", std::string("4 \0\1\2", 5))).find("binary"), std::string::npos);
}
TEST_F(BadFile, CorruptXz) {
  EXPECT_NE(file_error(write("c.graphml.xz", "not xz at all")).find("xz"), std::string::npos);
}

TEST(BadInput, TooManyVerticesAreRefusedFromTheHeader) {
  // Before any coordinate is parsed: the header's count is enough.
  EXPECT_ERROR("1000001 0 0 1 0 0 1", InputFormat::kPoly, "1000001 vertices; at most 1000000 are planned");
  EXPECT_ERROR("3 0/1 0/1 9/1 0/1 0/1 9/1 1 2000000 1/1 1/1 2/1 1/1 1/1 2/1", InputFormat::kPol,
               "hole 1: 2000000 vertices; at most");
}
TEST(BadInput, WrongVertexCount) {
  EXPECT_ERROR("5 0/1 0/1 1/1 0/1 1/1 1/1", InputFormat::kPol, "wrong vertex count");
  EXPECT_ERROR("3 0/1 0/1 1/1 0/1 1/1 1/1 7/1 8/1", InputFormat::kPol, "wrong vertex count");
  EXPECT_ERROR("0,0,1,0,1", InputFormat::kCsv, "wrong vertex count");
  EXPECT_ERROR("x 0 0 1 0 1 1", InputFormat::kPoly, "vertex count");
}
TEST(BadInput, NonNumericCoordinate) {
  EXPECT_ERROR("3 0/1 0/1 a/1 0/1 1/1 1/1", InputFormat::kPol, "not a number");
  EXPECT_ERROR("3 0 0 1 0 1 1..5", InputFormat::kPoly, "not a number");
  EXPECT_ERROR("POLYGON((0 0, 1 zero, 1 1))", InputFormat::kWkt, "not a number");
  EXPECT_ERROR(R"({"type":"Polygon","coordinates":[[[0,0],[1,"0"],[1,1]]]})", InputFormat::kGeoJson,
               "not a number");
}
TEST(BadInput, NonFiniteCoordinate) {
  EXPECT_ERROR("3 0 0 nan 0 1 1", InputFormat::kPoly, "non-finite");
  EXPECT_ERROR("POLYGON((0 0, inf 0, 1 1))", InputFormat::kWkt, "non-finite");
  EXPECT_ERROR("0,0,1,0,-Infinity,1", InputFormat::kCsv, "non-finite");
}
TEST(BadInput, ZeroDenominator) {
  EXPECT_ERROR("3 0/1 0/1 1/0 0/1 1/1 1/1", InputFormat::kPol, "zero denominator");
}
TEST(BadInput, AbsurdCoordinates) {
  EXPECT_ERROR("3 0 0 1e301 0 1 1", InputFormat::kPoly, "absurd coordinate");
  // Far from the origin for its size: doubles could not tell its vertices apart.
  EXPECT_ERROR("3 1e20 0 100000000000000000001 0 1e20 1", InputFormat::kPoly, "at most 1e15 times its span");
  EXPECT_ERROR("3 0 0 1e99999 0 1 1", InputFormat::kPoly, "out of range");
}
TEST(BadInput, FewerThanThreeVertices) {
  EXPECT_ERROR("2 0/1 0/1 1/1 0/1", InputFormat::kPol, "fewer than 3 vertices");
  EXPECT_ERROR("POLYGON((0 0, 1 1, 0 0))", InputFormat::kWkt, "fewer than 3 vertices");
  EXPECT_ERROR("POLYGON((0 0, 1 1, 1 1, 0 0, 1 1))", InputFormat::kWkt, "fewer than 3 distinct");
}
TEST(BadInput, ConsecutiveDuplicateVertices) {
  EXPECT_ERROR("POLYGON((0 0, 1 0, 1 0, 1 1, 0 1))", InputFormat::kWkt,
               "consecutive duplicate vertices 1 and 2");
}
TEST(BadInput, DuplicateVertexTouchesBoundary) {
  EXPECT_ERROR("POLYGON((0 0, 2 0, 1 1, 2 2, 0 2, 1 1))", InputFormat::kWkt,
               "vertex 5 duplicates vertex 2");
}
TEST(BadInput, ZeroArea) {
  EXPECT_ERROR("POLYGON((0 0, 1 1, 2 2, 3 3))", InputFormat::kWkt, "zero area");
}
TEST(BadInput, SelfIntersectingBoundaryNamesBothEdges) {
  EXPECT_ERROR("POLYGON((0 0, 4 0, 0 4, 4 4))", InputFormat::kWkt,
               "self-intersecting boundary: edge 1-2 and edge 3-0 intersect");
  // A large polygon with one crossing far from the start.
  std::string wkt = "POLYGON((";
  for (int i = 0; i <= 1000; ++i) wkt += std::to_string(i) + " 0, ";
  wkt += "1000 10, 600 10, 500 -5, 400 10, 0 10))";
  const std::string msg = error_of(wkt, InputFormat::kWkt);
  EXPECT_NE(msg.find("self-intersecting boundary"), std::string::npos) << msg;
  // (600,10)-(500,-5) is edge 1002-1003; it crosses the floor at x = 533.3, edge 533-534.
  EXPECT_NE(msg.find("edge 533-534 and edge 1002-1003 intersect"), std::string::npos) << msg;
}
TEST(BadInput, SelfTouchingBoundaryNamesVertexAndEdge) {
  // Vertex 3 = (2, 0) lies on edge 0-1 from (0,0) to (4,0).
  EXPECT_ERROR("POLYGON((0 0, 4 0, 4 4, 2 0, 0 4))", InputFormat::kWkt,
               "self-touching boundary: vertex 3 (2, 0) lies on edge 0-1");
  // The boundary doubles back on itself.
  EXPECT_ERROR("POLYGON((0 0, 4 0, 2 0, 2 2))", InputFormat::kWkt, "doubles back");
}
TEST(BadInput, BadHolesGetOneLineNamingTheRingsAndThePoint) {
  const std::string room = "POLYGON((0 0, 10 0, 10 10, 0 10)";
  EXPECT_ERROR(room + ", (20 20, 22 20, 22 22, 20 22))", InputFormat::kWkt, "hole 1 lies outside the outer ring");
  EXPECT_ERROR(room + ", (2 2, 6 2, 6 6, 2 6), (4 4, 8 4, 8 8, 4 8))", InputFormat::kWkt,
               "hole 2 crosses hole 1");
  EXPECT_ERROR(room + ", (2 2, 5 2, 5 5, 2 5), (5 5, 8 5, 8 8, 5 8))", InputFormat::kWkt,
               "hole 2 touches hole 1 at (5, 5)");
  EXPECT_ERROR(room + ", (2 2, 5 2, 5 5, 2 5), (5 3, 8 1, 8 4))", InputFormat::kWkt,
               "hole 2 touches hole 1 at (5, 3): hole 2 vertex 0 (5, 3) lies on hole 1 edge");
  EXPECT_ERROR(room + ", (8 2, 12 2, 12 4, 8 4))", InputFormat::kWkt, "hole 1 crosses the outer ring");
  EXPECT_ERROR(room + ", (0 2, 3 2, 3 4))", InputFormat::kWkt, "hole 1 touches the outer ring at (0, 2)");
  EXPECT_ERROR(room + ", (1 1, 9 1, 9 9, 1 9), (3 3, 4 3, 4 4, 3 4))", InputFormat::kWkt,
               "hole 2 lies inside hole 1 (nested rings");
  EXPECT_ERROR(room + ", (1 1, 2 1))", InputFormat::kWkt, "hole 1: fewer than 3 vertices");
  EXPECT_ERROR(room + ", (1 1, 2 1, 3 1))", InputFormat::kWkt, "hole 1: zero area");
  EXPECT_ERROR(room + ", (1 1, 4 1, 1 4, 4 4))", InputFormat::kWkt, "hole 1 crosses itself");
  // The same in the other formats that carry holes.
  EXPECT_ERROR("4 0/1 0/1 10/1 0/1 10/1 10/1 0/1 10/1 1 3 20/1 20/1 22/1 20/1 22/1 22/1", InputFormat::kPol,
               "hole 1 lies outside the outer ring");
  EXPECT_ERROR("0,0,10,0,10,-10,0,-10\n20,-20,22,-20,22,-22", InputFormat::kCsv, "hole 1 lies outside the outer ring");
  EXPECT_ERROR(R"({"type":"Polygon","coordinates":[[[0,0],[10,0],[10,10],[0,10]],[[20,20],[22,20],[22,22]]]})",
               InputFormat::kGeoJson, "hole 1 lies outside the outer ring");
  EXPECT_ERROR("4 0/1 0/1 10/1 0/1 10/1 10/1 0/1 10/1 2 3 1/1 1/1 2/1 1/1", InputFormat::kPol, "hole count 2 is more");
  EXPECT_ERROR("4 0/1 0/1 10/1 0/1 10/1 10/1 0/1 10/1 1 4 1/1 1/1 2/1 1/1 2/1 2/1 1/1", InputFormat::kPol,
               "hole 1: wrong vertex count");
}
TEST(BadInput, MalformedStructure) {
  EXPECT_ERROR("LINESTRING(0 0, 1 1)", InputFormat::kWkt, "not supported");
  EXPECT_ERROR("POLYGON((0 0, 1 0, 1 1)", InputFormat::kWkt, "malformed WKT");
  EXPECT_ERROR("{\"type\":\"Polygon\",", InputFormat::kGeoJson, "malformed JSON");
  EXPECT_ERROR(R"({"type":"Point","coordinates":[1,2]})", InputFormat::kGeoJson, "not supported");
  EXPECT_ERROR("<graphml><node id=\"a\"/></graphml>", InputFormat::kGraphml, "no vertex-coordinate");
}
TEST(BadInput, GraphmlThatIsNotNestedCycles) {
  const std::string head =
      R"(<graphml><key id="x" attr.name="vertex-coordinate-x"/><key id="y" attr.name="vertex-coordinate-y"/>)";
  std::string nodes;
  for (int i = 0; i < 6; ++i)
    nodes += "<node id=\"n" + std::to_string(i) + "\"><data key=\"x\">" + std::to_string(i % 3) +
             "</data><data key=\"y\">" + std::to_string(i / 3 * 5 + (i % 3 == 1)) + "</data></node>";
  const std::string two_triangles = head + nodes +
      R"(<edge source="n0" target="n1"/><edge source="n1" target="n2"/><edge source="n2" target="n0"/>
         <edge source="n3" target="n4"/><edge source="n4" target="n5"/><edge source="n5" target="n3"/></graphml>)";
  // Two cycles side by side: the larger is the outer wall, the other no hole inside it.
  EXPECT_ERROR(two_triangles, InputFormat::kGraphml, "hole 1 lies outside the outer ring");
  const std::string open_path = head + nodes +
      R"(<edge source="n0" target="n1"/><edge source="n1" target="n2"/></graphml>)";
  EXPECT_ERROR(open_path, InputFormat::kGraphml, "exactly 2");
}
TEST(BadInput, BadOptions) {
  SolveOptions options;
  for (double v : std::vector<double>{0.0, -1.0, std::nan(""), INFINITY}) {
    options.evader_speed = v;
    EXPECT_THROW(check_options(options), Error) << v;
  }
  EXPECT_THROW(parse_format_name("dxf"), Error);
  // A guard's speed V_e x ratio must stay a normal double.
  for (double v : {1e-300, 5e-324, 1e251, 1e308}) {
    options.evader_speed = v;
    EXPECT_THROW(check_options(options), Error) << v;
  }
  for (double v : {1e-250, 1e250}) {
    options.evader_speed = v;
    EXPECT_NO_THROW(check_options(options)) << v;
  }
  options.evader_speed = 1;
  for (double v : {-1.0, std::nan(""), 2e9}) {
    options.time_limit_seconds = v;
    EXPECT_THROW(check_options(options), Error) << v;
  }
}

// Issue 23: bounded cost per byte of input, numbers the report can write, and readings that are
// not silently chosen.
TEST(BadInput, CoordinatesWiderThanTheBitLimitAreRefused) {
  const std::string q = "1" + std::string(700, '0') + "7";  // a 2330-bit denominator
  EXPECT_ERROR("3 1/" + q + " 0/1 1/1 0/1 0/1 1/1", InputFormat::kPol,
               "vertex 0 has a coordinate whose denominator has 2329 bits (limit 2048; --max-coordinate-bits");
  RawPolygon raw = parse_polygon_text("3 1/" + q + " 0/1 1/1 0/1 0/1 1/1", InputFormat::kPol, "plan.txt");
  EXPECT_NO_THROW(validate_polygon(raw, 4096));
  EXPECT_THROW(validate_polygon(raw, 10), Error);
}

TEST(BadInput, VerticesEqualAsDoublesAreRefused) {
  EXPECT_ERROR("POLYGON((0 0, 10 0, 10 1e-400, 0 10, 0 0))", InputFormat::kWkt,
               "vertex 1 and vertex 2 differ but are the same point as doubles, (10, 0)");
  // Across rings too: a hole's vertex a hair from the outer ring's.
  EXPECT_ERROR("POLYGON((0 0, 10 0, 10 10, 0 10), (2 2, 2.0000000000000000001 2, 3 3))", InputFormat::kWkt,
               "same point as doubles");
}

TEST(BadInput, DuplicateJsonMembersAreRefused) {
  EXPECT_ERROR(R"({"type": "Polygon", "type": "Point", "coordinates": [[[0,0],[1,0],[0,1],[0,0]]]})",
               InputFormat::kGeoJson, "duplicate member \"type\" in one JSON object");
  EXPECT_ERROR(R"({"type": "Polygon", "coordinates": [[[0,0],[1,0],[0,1],[0,0]]], "coordinates": []})",
               InputFormat::kGeoJson, "duplicate member \"coordinates\"");
  // The same name in two objects is fine.
  EXPECT_EQ(error_of(R"({"type": "Feature", "properties": {"type": "room"}, "geometry": {"type": "Polygon",
               "coordinates": [[[0,0],[1,0],[0,1],[0,0]]]}})", InputFormat::kGeoJson), "");
}

TEST(BadInput, WktDimensionsAndEmptyGeometriesSayWhatTheyAre) {
  EXPECT_ERROR("POLYGON EMPTY", InputFormat::kWkt, "WKT POLYGON EMPTY has no vertices");
  EXPECT_ERROR("POLYGON Z EMPTY", InputFormat::kWkt, "WKT POLYGON Z EMPTY has no vertices");
  EXPECT_ERROR("POLYGON((0 0 1, 4 0 1, 0 4 1, 0 0 1))", InputFormat::kWkt, "a 3-D ring is written POLYGON Z");
  EXPECT_ERROR("POLYGON Z((0 0, 4 0, 0 4, 0 0))", InputFormat::kWkt, "Z coordinate with fewer than 3 values");
  // Z, M and ZM rings are planned in 2-D, with a note; so is PostGIS EWKT with an SRID.
  for (const std::string wkt : {"POLYGON Z ((0 0 1, 4 0 2, 0 4 3, 0 0 1))", "POLYGONM((0 0 1, 4 0 2, 0 4 3, 0 0 1))",
                                "SRID=4326;POLYGON ZM ((0 0 1 9, 4 0 2 9, 0 4 3 9, 0 0 1 9))",
                                "\xEF\xBB\xBFPOLYGON((0 0, 4 0, 0 4, 0 0))"}) {
    const Polygon p = validate_polygon(parse_polygon_text(wkt, InputFormat::kWkt, "plan.txt"));
    EXPECT_EQ(p.vertices.size(), 3u) << wkt;
    EXPECT_EQ(p.notes.size(), wkt.rfind("SRID", 0) == 0 ? 2u : wkt[0] == 'P' ? 1u : 0u) << wkt;
  }
}

TEST(BadInput, GraphmlIsReadByARealXmlParser) {
  // Valid GraphML the hand-written scanner refused: CDATA, character references, a namespace
  // prefix, key defaults, comments and a DOCTYPE without entities.
  const std::string head = R"(<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE graphml>
<g:graphml xmlns:g="http://graphml.graphdrawing.org/xmlns">
<g:key id="x" for="node" attr.name="vertex-coordinate-x"><g:default>0</g:default></g:key>
<g:key id="y" for="node" attr.name="vertex-coordinate-y"/>
<g:graph edgedefault="undirected"><!-- walls -->
)";
  const std::string nodes = R"(<g:node id="a"><g:data key="y">0</g:data></g:node>
<g:node id="b&amp;c"><g:data key="x"><![CDATA[4]]></g:data><g:data key="y">&#48;</g:data></g:node>
<g:node id="d"><g:data key="y">3</g:data></g:node>
<g:edge source="a" target="b&amp;c"/><g:edge source="b&amp;c" target="d"/><g:edge source="d" target="a"/>
)";
  const std::string tail = "</g:graph></g:graphml>";
  Polygon p = validate_polygon(parse_polygon_text(head + nodes + tail, InputFormat::kGraphml, "plan.txt"));
  EXPECT_EQ(p.size(), 3);  // a = (0,0) by the key's default, (4,0), d = (0,3)
  EXPECT_EQ(twice_signed_area(p.vertices), 12);
  // Bombs and malformed XML: one line each, naming the file.
  EXPECT_ERROR(R"(<?xml version="1.0"?><!DOCTYPE g [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;">]><graphml>&b;</graphml>)",
               InputFormat::kGraphml, "entity declarations are refused");
  std::string deep = "<graphml>";
  for (int i = 0; i < 100; ++i) deep += "<a>";
  EXPECT_ERROR(deep, InputFormat::kGraphml, "nested deeper than 64");
  EXPECT_ERROR(head + nodes + "</g:graph>", InputFormat::kGraphml, "malformed GraphML (line");
  EXPECT_ERROR("<graphml><node id='a'></graphml>", InputFormat::kGraphml, "mismatched tag");
  EXPECT_ERROR(head + nodes + R"(<g:node id="a"/>)" + tail, InputFormat::kGraphml, "node 'a' is defined twice");
}

TEST(BadInput, ByteOrderMarksAndCsvLayouts) {
  EXPECT_EQ(error_of("\xEF\xBB\xBF" "0,0,4,0,0,4", InputFormat::kCsv), "");
  EXPECT_EQ(error_of("\xEF\xBB\xBF" "3 0 0 4 0 0 4", InputFormat::kPoly), "");
  // One vertex per row (y up), with or without a header; blank rows between rings.
  EXPECT_EQ(error_of("x,y\n0,0\n4,0\n0,4\n", InputFormat::kCsv), "");
  EXPECT_EQ(error_of("0,0\r\n9,0\r\n9,9\r\n0,9\r\n\r\n1,1\r\n1,2\r\n2,2\r\n", InputFormat::kCsv), "");
  EXPECT_ERROR("x,y\n0,0\n4,0\nfour,4\n", InputFormat::kCsv, "row 4");
  EXPECT_ERROR("3 0/1 0/1 1/1 0/1 0/1 1/1 99999999999", InputFormat::kPol, "hole count '99999999999' is too large");
}

}  // namespace
}  // namespace guardspeed
