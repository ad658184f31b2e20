#include "report/write_plans.h"

#include <algorithm>
#include <sstream>

#include "geometry/exact_geometry.h"
#include "report/write_geojson.h"
#include "strategy/strategy.h"

namespace guardspeed {

using json = nlohmann::ordered_json;

int mobile_guards(const Report& r) {
  if (r.cover_delivered) return static_cast<int>(r.cover_mobile_cells.size()) + r.cover_patrols();
  int m = 0;
  for (const GuardCell& g : guard_cells(r)) m += g.kind == GuardKind::kMobile;
  return m;
}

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
  json crs;  // the plans' "crs" member (report_to_geojson's) when they all have the same one
  for (std::size_t k = 0; k < reports.size(); ++k) {
    const Report& r = reports[k];
    json one = report_to_geojson(r);
    const json mine = one.contains("crs") ? one["crs"] : json();
    if (k == 0) crs = mine;
    else if (crs != mine) crs = nullptr;
    for (json& f : one["features"]) {
      json props = {{"plan", r.plan_name}};
      for (auto it = f["properties"].begin(); it != f["properties"].end(); ++it) props[it.key()] = std::move(it.value());
      json g = {{"type", "Feature"}, {"id", features.size()}, {"geometry", std::move(f["geometry"])},
                {"properties", std::move(props)}};
      features.push_back(std::move(g));
    }
  }
  json out = {{"type", "FeatureCollection"}};
  if (!crs.is_null()) out["crs"] = std::move(crs);
  out["features"] = std::move(features);
  return out;
}

}  // namespace guardspeed
