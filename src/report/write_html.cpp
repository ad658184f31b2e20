#include "report/write_html.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/exact_geometry.h"
#include "report/svg_layout.h"
#include "report/viewer_assets.h"
#include "strategy/plan_guards.h"
#include "strategy/strategy.h"
#include "strategy/verify_strategy.h"

namespace guardspeed {

namespace {

using json = nlohmann::json;

/// Coordinates back in the input's frame (the stages work in the input's times 2^k), rounded to
/// 9 significant digits of the plan's span: plenty for a picture, a third of the bytes.
struct Unframe {
  int k = 0;
  double quantum = 0;
  double operator()(double v) const {
    const double x = std::ldexp(v, -k);
    return quantum > 0 ? std::round(x / quantum) * quantum : x;
  }
  json point(const PointD& p) const { return json::array({(*this)(p.x), (*this)(p.y)}); }
  json point(const Point& p) const { return point(to_double(p)); }
  template <class P>
  json ring(const std::vector<P>& pts) const {
    json a = json::array();
    for (const P& p : pts) a.push_back(point(p));
    return a;
  }
  double length(double v) const { return std::ldexp(v, -k); }
};

std::string text(const unsigned char* bytes, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(bytes), size);
}

std::string ratio_text(double v) { return format_up("%.6g", v); }

json guard_json(const GuardCell& g, int cell, const Unframe& u, double evader_speed) {
  json j = {{"cell", cell}, {"kind", g.kind == GuardKind::kStatic ? "static" : "mobile"}, {"pieces", g.pieces}};
  if (g.kind == GuardKind::kStatic) {
    j["at"] = u.point(g.position);
    return j;
  }
  const CellStrategy strategy(g);
  j["at"] = u.point(g.roadmap.hub);
  j["speed_ratio"] = g.speed_ratio;
  j["speed_text"] = ratio_text(g.speed_ratio);
  j["guard_speed_text"] = format_up("%.6g", mul_up(g.speed_ratio, evader_speed));
  json spokes = json::array();
  for (std::size_t s = 0; s < g.roadmap.spokes.size(); ++s) {
    const Shadow& sh = strategy.shadows()[s];
    spokes.push_back({{"path", u.ring(g.roadmap.spokes[s].path.points)},
                      {"corner", u.point(sh.corner)},
                      {"end", u.point(sh.end)},
                      {"radius", s < g.radii.size() ? u.length(g.radii[s]) : 0.0},
                      {"pocket", u.ring(sh.pocket)}});
  }
  j["spokes"] = spokes;
  j["ring"] = u.ring(g.ring);
  return j;
}

}  // namespace

json viewer_data(const Report& r, const SimulationResult* run) {
  const auto& v = r.polygon.vertices;
  const auto [minx, miny, maxx, maxy] = bounding_box(r.cut ? r.cut->outer : v);
  Unframe u{r.frame_exponent, 0};
  const double span = std::ldexp(std::max(maxx - minx, maxy - miny), -r.frame_exponent);
  if (span > 0 && std::isfinite(span)) u.quantum = std::pow(10.0, std::floor(std::log10(span)) - 8);
  json d;
  d["schema"] = "guardspeed-viewer/1";
  d["path"] = r.path;
  d["title"] = r.path.substr(r.path.find_last_of('/') + 1);
  d["units"] = r.units;
  d["n"] = r.cut ? r.cut->input_vertices() : r.polygon.size();
  d["holes_count"] = r.holes;
  d["outer"] = u.ring(r.cut ? r.cut->outer : v);
  d["holes"] = json::array();
  if (r.cut)
    for (const auto& hole : r.cut->holes) d["holes"].push_back(u.ring(hole));
  d["evader_speed"] = r.evader_speed;
  d["guards_total"] = r.guards_total;
  d["speed_ratio"] = r.speed_ratio;
  d["speed_text"] = ratio_text(r.speed_ratio);
  d["guard_speed_text"] = format_up("%.6g", mul_up(r.speed_ratio, r.evader_speed));
  d["proved"] = r.proved();
  d["plan_kind"] = r.plan_kind();

  json pieces = json::array();
  for (const Piece& p : r.partition.pieces) pieces.push_back(u.ring(cycle_points(v, p.vertices)));
  d["pieces"] = pieces;

  // The cells (the delivered cell plan's, or the pieces without verification), and their guards
  // in the order the simulation numbers them (guard_cells).
  json cells = json::array(), guards = json::array();
  const auto add_cell = [&](const std::vector<int>& vertices, const std::vector<int>& piece_ids,
                            const std::vector<GuardCell>& own, const std::string& status, int subcells, double ratio) {
    const int id = static_cast<int>(cells.size());
    json gi = json::array();
    bool mobile = false;
    for (const GuardCell& g : own) {
      gi.push_back(guards.size());
      guards.push_back(guard_json(g, id, u, r.evader_speed));
      mobile |= g.kind == GuardKind::kMobile;
    }
    cells.push_back({{"id", id},
                     {"ring", u.ring(cycle_points(v, vertices))},
                     {"pieces", piece_ids},
                     {"kind", own.size() > 1 ? "split" : mobile ? "mobile" : "static"},
                     {"guards", gi},
                     {"status", status},
                     {"subcells", subcells},
                     {"speed_ratio", ratio},
                     {"speed_text", ratio_text(ratio)}});
  };
  if (!r.cells.empty()) {
    for (const MergedCell& c : r.cells)
      add_cell(c.vertices, c.pieces, c.guards, verify_status_name(verify_status_of(c.check.proof)), c.check.subcells,
               c.speed_ratio);
  } else {
    for (int k = 0; k < static_cast<int>(r.plans.size()); ++k) {
      const std::vector<GuardCell> own = piece_guard_cells(r, k);
      double ratio = 0;
      for (const GuardCell& g : own) ratio = std::max(ratio, g.speed_ratio);
      const bool checked = k < static_cast<int>(r.verification.size());
      add_cell(r.partition.pieces[k].vertices, {k}, own,
               checked ? verify_status_name(r.verification[k].status) : "skipped",
               checked ? r.verification[k].check.subcells : 0, ratio);
    }
  }
  d["cells"] = cells;
  d["guards"] = guards;

  if (r.cover_delivered && r.static_cover) {
    const cover::StaticCover& c = *r.static_cover;
    json cp = json::array();
    // A patrol's pieces take colour ids after the static guards'.
    for (const cover::CoverPiece& p : c.pieces) cp.push_back({{"ring", u.ring(p.polygon)}, {"guard", c.holder(p)}});
    json patrols = json::array();
    for (const cover::Patrol& q : c.patrols) patrols.push_back(u.ring(std::vector<Point>{q.a, q.b}));
    d["cover"] = {{"guards", u.ring(c.guards)},
                  {"pieces", cp},
                  {"witnesses", u.ring(c.lower_bound_witnesses)},
                  {"lower_bound", c.lower_bound()},
                  {"verdict", c.verdict == cover::CoverVerdict::kProved ? "proved" : "unfinished"},
                  {"check", r.cover_check.empty() ? "passed" : r.cover_check},
                  {"mobile_cells", r.cover_mobile_cells},
                  {"patrols", patrols}};
  }

  if (run && !run->frames.empty()) {
    // Only guards that move are stored per frame; at most 1500 frames, evenly kept.
    // (In a static cover or mixed plan only the plan's mobile cells' guards move.)
    std::vector<int> moving;
    for (std::size_t i = 0; i < guards.size(); ++i)
      if (guards[i]["kind"] == "mobile" && r.cell_in_plan(guards[i]["cell"].get<int>())) moving.push_back(static_cast<int>(i));
    const std::size_t total = run->frames.size(), keep = std::min<std::size_t>(total, 1500);
    json times = json::array(), intruder = json::array(), state = json::array(), positions = json::array();
    for (std::size_t f = 0; f < keep; ++f) {
      const Frame& fr = run->frames[keep > 1 ? f * (total - 1) / (keep - 1) : 0];
      times.push_back(fr.time);
      intruder.push_back(u.point(fr.intruder));
      state.push_back(fr.own_guard ? 0 : fr.in_sight ? 1 : 2);
      json at = json::array();
      for (int i : moving) at.push_back(i < static_cast<int>(fr.guards.size()) ? u.point(fr.guards[i]) : json(nullptr));
      positions.push_back(at);
    }
    d["simulation"] = {{"steps", run->steps},
                       {"duration", run->duration},
                       {"in_sight_share", run->share_in_sight()},
                       {"own_guard_share", run->steps ? static_cast<double>(run->steps_own_guard) / run->steps : 1.0},
                       {"moving", moving},
                       {"times", times},
                       {"intruder", intruder},
                       {"state", state},
                       {"positions", positions}};
  }
  return d;
}

void write_html(const Report& report, const SimulationResult* run, std::ostream& out) {
  // The data sits in a JSON script element: "</" is written "<\/" (JSON reads "\/" as "/"), so no
  // string in it can close the element.
  const std::string data = viewer_data(report, run).dump();
  std::string safe;
  safe.reserve(data.size() + 16);
  for (std::size_t i = 0; i < data.size(); ++i) {
    safe += data[i];
    if (data[i] == '<' && i + 1 < data.size() && data[i + 1] == '/') safe += '\\';
  }
  const std::string title = xml_escape("guardspeed: " + report.path.substr(report.path.find_last_of('/') + 1));
  const std::pair<std::string, std::string> fills[] = {{"GUARDSPEED_TITLE", title},
                                                       {"/*GUARDSPEED_CSS*/", text(viewer::kCss, viewer::kCssSize)},
                                                       {"GUARDSPEED_DATA", safe},
                                                       {"/*GUARDSPEED_JS*/", text(viewer::kJs, viewer::kJsSize)}};
  // The template's marks in their order; what fills them is never scanned again.
  const std::string page = text(viewer::kHtml, viewer::kHtmlSize);
  std::size_t at = 0;
  for (const auto& [mark, text] : fills) {
    const std::size_t found = page.find(mark, at);
    if (found == std::string::npos) throw std::logic_error("viewer template lacks " + mark);
    out << page.substr(at, found - at) << text;
    at = found + mark.size();
  }
  out << page.substr(at);
}

}  // namespace guardspeed
