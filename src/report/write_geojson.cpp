#include "report/write_geojson.h"

#include <cmath>

#include "geometry/exact_geometry.h"
#include "report/frame_scale.h"
#include "merge/merge_cells.h"
#include "strategy/plan_guards.h"
#include "strategy/strategy.h"

namespace guardspeed {

namespace {

using json = nlohmann::ordered_json;

json position(const Point& p) {
  const PointD d = nearest_double(p);
  return json::array({d.x, d.y});
}

/// A closed GeoJSON ring (first position repeated), counter-clockwise as RFC 7946 asks.
json ring(const std::vector<Point>& pts) {
  json out = json::array();
  for (const Point& p : pts) out.push_back(position(p));
  if (!pts.empty()) out.push_back(position(pts.front()));
  return out;
}

/// A list of ids as one text, "3,5,7": Shapefile, FlatGeobuf and GeoPandas keep no lists.
std::string list_text(const std::vector<int>& ids) {
  std::string s;
  for (int id : ids) s += (s.empty() ? "" : ",") + std::to_string(id);
  return s;
}

json feature(json geometry, json properties) {
  return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

json polygon(const std::vector<Point>& pts) { return {{"type", "Polygon"}, {"coordinates", json::array({ring(pts)})}}; }

/// The band of half-width r round the segment [a, b] (a stadium), counter-clockwise, 16 points per
/// half circle: the dynamic zone before it is clipped to its cell.
json stadium(const PointD& a, const PointD& b, double r) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const double ux = len > 0 ? (b.x - a.x) / len : 1, uy = len > 0 ? (b.y - a.y) / len : 0;
  const double base = std::atan2(uy, ux);
  constexpr double kPi = 3.14159265358979323846;
  json out = json::array();
  for (int half = 0; half < 2; ++half) {
    const PointD& c = half == 0 ? b : a;
    for (int k = 0; k <= 16; ++k) {
      const double t = base - kPi / 2 + half * kPi + kPi * k / 16;
      out.push_back(json::array({c.x + r * std::cos(t), c.y + r * std::sin(t)}));
    }
  }
  out.push_back(out.front());
  return {{"type", "Polygon"}, {"coordinates", json::array({out})}};
}

}  // namespace

json report_to_geojson(const Report& r) {
  const std::vector<Point>& v = r.polygon.vertices;
  json features = json::array();
  json plan = polygon(r.cut ? r.cut->outer : v);
  if (r.cut)
    for (const auto& hole : r.cut->holes) plan["coordinates"].push_back(ring(hole));
  features.push_back(feature(plan, {{"kind", "floor_plan"},
                                          {"source", r.path},
                                          {"n", r.cut ? r.cut->input_vertices() : r.polygon.size()},
                                          {"holes", r.holes},
                                          {"plan_kind", r.plan_kind()},
                                          {"guards", r.guards_total},
                                          {"speed_ratio", r.speed_ratio},
                                          {"guard_speed", mul_up(r.speed_ratio, r.evader_speed)},
                                          {"proved", r.proved()}}));
  for (std::size_t k = 0; k < r.partition.pieces.size(); ++k) {
    const bool verified = k < r.verification.size();
    features.push_back(feature(
        polygon(cycle_points(v, r.partition.pieces[k].vertices)),
        {{"kind", "piece"},
         {"piece", k},
         {"plan", plan_kind_name(r.plans[k].plan)},
         {"guards", guard_count(r.plans[k])},
         {"speed_ratio", piece_speed_ratio(r.mobile[k])},
         {"verification", verified ? verify_status_name(r.verification[k].status) : std::string("skipped")}}));
  }
  // The guards are the delivered plan's: a cell plan's guards, or a static cover's (or mixed
  // plan's) static guards, patrols and the mobile guards of its mobile cells. Every cell is
  // written, `in_plan` saying whether its own guards are the plan's.
  int guard_id = 0;
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    const MergedCell& c = r.cells[i];
    features.push_back(feature(polygon(cycle_points(v, c.vertices)),
                               {{"kind", "cell"},
                                {"cell", i},
                                {"pieces", list_text(c.pieces)},
                                {"guards", c.guards.size()},
                                {"speed_ratio", c.speed_ratio},
                                {"verification", verify_status_name(verify_status_of(c.check.proof))},
                                {"in_plan", r.cell_in_plan(static_cast<int>(i))}}));
    if (!r.cell_in_plan(static_cast<int>(i))) continue;
    for (const GuardCell& g : c.guards) {
      const int id = guard_id++;
      if (g.kind == GuardKind::kStatic) {
        features.push_back(feature({{"type", "Point"}, {"coordinates", position(g.position)}},
                                   {{"kind", "static_guard"}, {"guard", id}, {"cell", i}, {"speed_ratio", 0.0}}));
        continue;
      }
      features.push_back(feature({{"type", "Point"}, {"coordinates", position(g.roadmap.hub)}},
                                 {{"kind", "hub"}, {"guard", id}, {"cell", i}, {"speed_ratio", g.speed_ratio}}));
      const CellStrategy s(g);
      for (std::size_t j = 0; j < g.roadmap.spokes.size(); ++j) {
        json line = json::array();
        for (const Point& p : g.roadmap.spokes[j].path.points) line.push_back(position(p));
        features.push_back(feature({{"type", "LineString"}, {"coordinates", line}},
                                   {{"kind", "spoke"},
                                    {"guard", id},
                                    {"cell", i},
                                    {"corner", r.cut ? r.cut->origin[g.roadmap.spokes[j].corner] : g.roadmap.spokes[j].corner},
                                    {"length", s.spoke_length(static_cast<int>(j))},
                                    {"radius", g.radii[j]}}));
        const Shadow& sh = s.shadows()[j];
        if (!sh.pocket.empty())
          features.push_back(feature(polygon(sh.pocket), {{"kind", "pocket"}, {"guard", id}, {"cell", i}, {"spoke", j}}));
        features.push_back(feature(stadium(nearest_double(sh.corner), nearest_double(sh.end), g.radii[j]),
                                   {{"kind", "zone"},
                                    {"guard", id},
                                    {"cell", i},
                                    {"spoke", j},
                                    {"radius", g.radii[j]},
                                    {"clipped", false},
                                    {"note", "the band round the shadow ray; the zone is its part in the cell, outside the pocket"}}));
      }
    }
  }
  if (r.cover_delivered && r.static_cover) {
    // The cover's static guards and patrols, then the pieces of its proof, each with the guard
    // (the feature's `guard`) that sees it whole.
    const int first = guard_id;
    const cover::StaticCover& s = *r.static_cover;
    std::vector<int> pieces(s.guards.size() + s.patrols.size(), 0);
    for (const cover::CoverPiece& p : s.pieces) ++pieces[s.holder(p)];
    for (std::size_t i = 0; i < s.guards.size(); ++i)
      features.push_back(feature({{"type", "Point"}, {"coordinates", position(s.guards[i])}},
                                 {{"kind", "static_guard"},
                                  {"guard", guard_id++},
                                  {"speed_ratio", 0.0},
                                  {"cover_pieces", pieces[i]}}));
    for (std::size_t i = 0; i < s.patrols.size(); ++i)
      features.push_back(feature({{"type", "LineString"},
                                  {"coordinates", json::array({position(s.patrols[i].a), position(s.patrols[i].b)})}},
                                 {{"kind", "patrol"},
                                  {"guard", guard_id++},
                                  {"speed_ratio", s.patrols[i].speed_ratio},
                                  {"cover_pieces", pieces[s.guards.size() + i]},
                                  {"note", "a guard at the point of the segment nearest to the intruder"}}));
    for (const cover::CoverPiece& p : s.pieces)
      features.push_back(feature(polygon(p.polygon),
                                 {{"kind", "cover_piece"},
                                  {"guard", first + s.holder(p)},
                                  {"triangle", p.triangle}}));
  }
  if (r.frame_exponent != 0)  // the stages' frame back to the input's: coordinates and lengths
    for (json& f : features) {
      scale_numbers(f["geometry"]["coordinates"], -r.frame_exponent);
      for (const char* key : {"length", "radius"})
        if (f["properties"].contains(key)) scale_numbers(f["properties"][key], -r.frame_exponent);
    }
  // Every feature gets a top-level id unique in the file (GDAL takes it as the feature id), and
  // the collection the plan's CRS when one was stated (the legacy "crs" member, which GDAL and
  // QGIS read; RFC 7946 readers ignore it).
  for (std::size_t i = 0; i < features.size(); ++i) {
    json f = {{"type", "Feature"}, {"id", i}};
    for (auto it = features[i].begin(); it != features[i].end(); ++it)
      if (it.key() != "type") f[it.key()] = std::move(it.value());
    features[i] = std::move(f);
  }
  json out = {{"type", "FeatureCollection"}};
  if (!r.crs.empty())
    out["crs"] = {{"type", "name"}, {"properties", {{"name", "urn:ogc:def:crs:EPSG::" + r.crs.substr(5)}}}};
  out["features"] = std::move(features);
  return out;
}

void write_geojson(const Report& report, std::ostream& out) { out << report_to_geojson(report).dump(1) << '\n'; }

}  // namespace guardspeed
