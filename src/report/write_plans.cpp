#include "report/write_plans.h"

#include <algorithm>
#include <sstream>

#include "geometry/exact_geometry.h"
#include "report/write_geojson.h"
#include "strategy/strategy.h"

namespace guardspeed {

namespace {

using json = nlohmann::ordered_json;

/// Mobile guards of the delivered plan.
int mobile_guards(const Report& r) {
  if (r.cover_delivered) return static_cast<int>(r.cover_mobile_cells.size());
  int m = 0;
  for (const GuardCell& g : guard_cells(r)) m += g.kind == GuardKind::kMobile;
  return m;
}

}  // namespace

json plans_total(const std::vector<Report>& reports) {
  int proved = 0, guards = 0, mobile = 0, partition = 0;
  double speed = 0, guard_speed = 0;
  for (const Report& r : reports) {
    proved += r.proved();
    guards += r.guards_total;
    mobile += mobile_guards(r);
    partition += r.cells.empty() ? r.guards_total : r.partition_guards_total;
    speed = std::max(speed, r.speed_ratio);
    guard_speed = std::max(guard_speed, mul_up(r.speed_ratio, r.evader_speed));
  }
  const int n = static_cast<int>(reports.size());
  return {{"plans", n},
          {"proved", proved},
          {"guards_total", guards},
          {"static_guards", guards - mobile},
          {"mobile_guards", mobile},
          {"partition_guards_total", partition},
          {"speed_ratio", speed},
          {"guard_speed", guard_speed},
          {"verdict", proved == n ? "proved" : "not proved"}};
}

void write_plans_json(const std::vector<Report>& reports, std::ostream& out, ReportDetail detail) {
  const Report& first = reports.front();
  json head = {{"schema", "guardspeed-plans/1"},
               {"input", {{"path", first.path}, {"format", format_name(first.format)}, {"plans", reports.size()}}},
               {"total", plans_total(reports)}};
  if (!first.polygon.sha256.empty()) head["input"]["sha256"] = first.polygon.sha256;
  std::string text = head.dump(1);
  text.pop_back();  // the closing brace: the plans follow
  out << text << ",\n \"plans\": [\n";
  for (std::size_t i = 0; i < reports.size(); ++i) {
    std::ostringstream one;
    write_json(reports[i], one, detail);
    std::string s = one.str();
    while (!s.empty() && s.back() == '\n') s.pop_back();
    out << s << (i + 1 < reports.size() ? ",\n" : "\n");
  }
  out << " ]\n}\n";
}

json plans_to_geojson(const std::vector<Report>& reports) {
  json features = json::array();
  std::string crs = reports.empty() ? "" : reports.front().crs;
  for (const Report& r : reports) {
    if (r.crs != crs) crs.clear();
    json one = report_to_geojson(r);
    for (json& f : one["features"]) {
      json props = {{"plan", r.plan_name}};
      for (auto it = f["properties"].begin(); it != f["properties"].end(); ++it) props[it.key()] = std::move(it.value());
      json g = {{"type", "Feature"}, {"id", features.size()}, {"geometry", std::move(f["geometry"])},
                {"properties", std::move(props)}};
      features.push_back(std::move(g));
    }
  }
  json out = {{"type", "FeatureCollection"}};
  if (!crs.empty())
    out["crs"] = {{"type", "name"}, {"properties", {{"name", "urn:ogc:def:crs:EPSG::" + crs.substr(5)}}}};
  out["features"] = std::move(features);
  return out;
}

}  // namespace guardspeed
