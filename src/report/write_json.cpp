#include "report/write_json.h"

#include <algorithm>
#include <cmath>

#include "geometry/exact_geometry.h"
#include "report/frame_scale.h"
#include "io/read_polygon.h"
#include "merge/merge_cells.h"
#include "partition/partition.h"
#include "strategy/plan_guards.h"
#include "stop.h"

namespace guardspeed {

namespace {

using json = nlohmann::ordered_json;

json point_json(const Point& p) { return json::array({nearest_double(p.x), nearest_double(p.y)}); }

json ring_json(const std::vector<Point>& ring) {
  json out = json::array();
  for (const Point& p : ring) out.push_back(point_json(p));
  return out;
}

json ring_json(const std::vector<PointD>& ring) {
  json out = json::array();
  for (const PointD& p : ring) out.push_back(json::array({p.x, p.y}));
  return out;
}

void geometry_fields(const PieceGeometry& g, json& into) {
  into["reflex"] = g.reflex;
  json regions = json::array();
  for (const StarRegion& s : g.star_regions)
    regions.push_back({{"reflex", s.reflex}, {"polygon", ring_json(s.boundary)}, {"area", s.area}});
  into["star_regions"] = regions;
  into["kernel"] = ring_json(g.kernel);
  into["kernel_area"] = g.kernel_area;
}

/// A roadmap's spokes with their radii (0 where a radius is missing).
json spokes_json(const Roadmap& roadmap, const std::vector<double>& radii) {
  json spokes = json::array();
  for (std::size_t j = 0; j < roadmap.spokes.size(); ++j) {
    const Spoke& s = roadmap.spokes[j];
    spokes.push_back({{"corner", s.corner},
                      {"end", point_json(s.path.points.back())},
                      {"path", ring_json(s.path.points)},
                      {"length", s.path.length},
                      {"radius", j < radii.size() ? radii[j] : 0.0}});
  }
  return spokes;
}

json guard_json(const Guard& guard, bool split, const std::vector<MobilePlan>& mobile) {
  json g;
  g["kind"] = guard.kind == GuardKind::kStatic ? "static" : "mobile";
  if (guard.position) g["position"] = point_json(*guard.position);
  if (split) g["part"] = guard.part;
  for (const MobilePlan& m : mobile) {
    if (guard.kind != GuardKind::kMobile || m.part != guard.part) continue;
    g["hub"] = point_json(m.roadmap.hub);
    g["spokes"] = spokes_json(m.roadmap, m.speed.radii);
  }
  return g;
}

json verification_json(VerifyStatus status, const CellCheck& c, const std::string& replan) {
  json v = {{"status", verify_status_name(status)},
            {"replanned", replan.empty() ? json(nullptr) : json(replan)},
            {"certificate", {{"subcells", c.subcells}}},
            {"reason", c.reason.empty() ? json(nullptr) : json(c.reason)},
            {"lipschitz_ratio", c.lipschitz_ratio},
            {"lipschitz_bound", c.bound},
            {"counterexample", c.counterexample ? point_json(*c.counterexample) : json(nullptr)},
            {"counterexample_guard", c.counterexample_guard ? point_json(*c.counterexample_guard) : json(nullptr)}};
  // The sampled check runs where the proof gave up; its verdict is reported beside.
  if (c.sampled)
    v["sampled"] = {{"samples", c.samples}, {"violations", c.violations}, {"ok", c.samples_ok()}};
  return v;
}

/// A guard of a delivered cell: static (its position) or mobile (hub, spokes with radii).
json guard_cell_json(const GuardCell& g) {
  json j = {{"vertices", g.vertices}};
  if (g.kind == GuardKind::kStatic) {
    j["kind"] = "static";
    j["position"] = point_json(g.position);
    return j;
  }
  j["kind"] = "mobile";
  j["hub"] = point_json(g.roadmap.hub);
  j["spokes"] = spokes_json(g.roadmap, g.radii);
  j["speed_ratio"] = g.speed_ratio;
  return j;
}

/// With holes the stages index the cut polygon's vertices; the report indexes the input's (the
/// outer ring's vertices, then each hole's): every vertex index under these keys is mapped.
void map_indices(json& j, const std::vector<int>& origin) {
  if (j.is_number_integer()) j = origin.at(j.get<std::size_t>());
  else if (j.is_array())
    for (json& v : j) map_indices(v, origin);
}

void renumber(json& j, const std::vector<int>& origin) {
  static const char* const keys[] = {"vertices", "reflex", "split_diagonal", "replan_diagonals", "corner"};
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (std::any_of(std::begin(keys), std::end(keys), [&](const char* k) { return it.key() == k; }))
        map_indices(it.value(), origin);
      else
        renumber(it.value(), origin);
    }
  } else if (j.is_array()) {
    for (json& v : j) renumber(v, origin);
  }
}

/// Maps a report written in the stages' frame (coordinates times 2^k) back to the input's: every
/// number under a coordinate key times 2^-k, lengths likewise, areas times 2^-2k. Exact (doubles
/// scale by powers of two without rounding in their normal range).
void unframe(json& j, int k) {
  static const char* const points[] = {"polygon", "holes", "kernel", "position", "hub", "end", "path",
                                       "counterexample", "counterexample_guard", "private_witness",
                                       "lower_bound_witnesses"};
  static const char* const lengths[] = {"length", "radius"};
  static const char* const areas[] = {"area", "kernel_area"};
  const auto in = [](const auto& keys, const std::string& key) {
    return std::any_of(std::begin(keys), std::end(keys), [&](const char* k) { return key == k; });
  };
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (in(points, it.key()) || in(lengths, it.key())) scale_numbers(it.value(), -k);
      else if (in(areas, it.key())) scale_numbers(it.value(), -2 * k);
      else unframe(it.value(), k);
    }
  } else if (j.is_array()) {
    for (json& v : j) unframe(v, k);
  }
}

}  // namespace

static json static_cover_json(const Report& r) {
  json c;
  c["delivered"] = r.cover_delivered;
  if (!r.cover_note.empty()) c["note"] = r.cover_note;
  if (!r.static_cover) return c;
  const cover::StaticCover& s = *r.static_cover;
  c["verdict"] = s.verdict == cover::CoverVerdict::kProved ? "proved" : "unfinished";
  if (!s.reason.empty()) c["reason"] = s.reason;
  c["check"] = r.cover_check.empty() ? json("passed") : json(r.cover_check);
  // Each guard with what it must see: the proof's pieces it holds, and a point no other guard sees.
  std::vector<int> pieces(s.guards.size(), 0);
  std::vector<Rational> area(s.guards.size(), 0);
  std::vector<int> patrol_pieces(s.patrols.size(), 0);
  std::vector<Rational> patrol_area(s.patrols.size(), 0);
  for (const cover::CoverPiece& p : s.pieces) {
    if (p.patrol >= 0) ++patrol_pieces[p.patrol], patrol_area[p.patrol] += twice_signed_area(p.polygon) / 2;
    else ++pieces[p.guard], area[p.guard] += twice_signed_area(p.polygon) / 2;
  }
  json guards = json::array();
  for (std::size_t i = 0; i < s.guards.size(); ++i)
    guards.push_back({{"position", point_json(s.guards[i])},
                      {"private_witness", point_json(s.private_witness[i])},
                      {"pieces", pieces[i]},
                      {"area", nearest_double(area[i])}});
  c["guards"] = guards;
  // Patrols: a guard at the point of the segment nearest to the intruder (docs/static_cover.md).
  json patrols = json::array();
  for (std::size_t i = 0; i < s.patrols.size(); ++i)
    patrols.push_back({{"a", point_json(s.patrols[i].a)},
                       {"b", point_json(s.patrols[i].b)},
                       {"speed_ratio", s.patrols[i].speed_ratio},
                       {"private_witness", point_json(s.patrols[i].private_witness)},
                       {"pieces", patrol_pieces[i]},
                       {"area", nearest_double(patrol_area[i])}});
  c["patrols"] = patrols;
  c["mobile_cells"] = r.cover_mobile_cells;  // mixed plans: the cells (ids of `cells`) whose mobile guards hold them
  c["lower_bound"] = s.lower_bound();
  c["lower_bound_witnesses"] = ring_json(s.lower_bound_witnesses);
  c["discretisation_optimal"] = s.discretisation_optimal;
  c["proof_pieces"] = s.pieces.size();
  c["rounds"] = s.iterations;
  c["witnesses"] = s.witnesses;
  c["candidates"] = s.candidates;
  return c;
}

/// Piece k of the report, in the input's numbering and frame.
json piece_json(const Report& r, std::size_t k) {
  const Piece& piece = r.partition.pieces[k];
  const PiecePlan& plan = r.plans[k];
  json p;
  p["id"] = static_cast<int>(k);
  p["vertices"] = piece.vertices;
  p["edges"] = static_cast<int>(piece.vertices.size());
  p["leftover"] = piece.leftover;
  if (!r.loop_pieces.empty()) p["on_hole_loop"] = r.loop_pieces[k] != 0;
  geometry_fields(plan.geometry, p);
  p["plan"] = plan_kind_name(plan.plan);
  if (plan.split) {
    p["split_diagonal"] = {plan.split->a, plan.split->b};
    json parts = json::array();
    for (const PiecePart& part : plan.parts) {
      json q;
      q["vertices"] = part.vertices;
      geometry_fields(part.geometry, q);
      q["plan"] = plan_kind_name(part.plan);
      parts.push_back(q);
    }
    p["parts"] = parts;
  }
  json guards = json::array();
  const std::vector<MobilePlan>& mobile = r.mobile[k];
  for (const Guard& g : plan.guards) guards.push_back(guard_json(g, plan.split.has_value(), mobile));
  p["guards"] = guards;
  p["speed_ratio"] = piece_speed_ratio(mobile);
  if (!mobile.empty()) {
    const MobilePlan& m = *std::max_element(mobile.begin(), mobile.end(), [](const MobilePlan& a, const MobilePlan& b) {
      return a.speed.ratio < b.speed.ratio;
    });
    p["binding"] = m.speed.binding;
    p["solver"] = m.speed.solver;
    p["solver_status"] = solvers::status_name(m.speed.status);
    if (!m.speed.message.empty()) p["solver_message"] = m.speed.message;
    p["closed_form_ratio"] = m.closed_form_ratio;
    p["roadmap"] = m.roadmap.builder;
    if (m.joint) {
      p["joint"] = {{"fixed_ratio", m.joint->fixed_ratio},
                    {"ipopt_ratio", m.joint->ipopt_ratio},
                    {"nlopt_ratio", m.joint->nlopt_ratio},
                    {"ipopt_status", m.joint->ipopt_status},
                    {"nlopt_status", m.joint->nlopt_status},
                    {"improvement", m.joint->fixed_ratio > 0 ? 1 - m.speed.ratio / m.joint->fixed_ratio : 0.0}};
    }
    if (m.roadmap.builder != "exact" && !m.joint) {
      p["exact_roadmap_ratio"] = m.exact_roadmap_ratio;
      p["roadmap_fallback_legs"] = m.ompl_fallbacks;
    }
  }
  if (k < r.verification.size()) {
    const PieceVerification& v = r.verification[k];
    p["verification"] = verification_json(v.status, v.check, v.replan);
    if (!v.replan.empty()) {
      p["paper_speed_ratio"] = v.paper_speed_ratio;
      p["paper_guards"] = v.paper_guards;
      p["replan"] = v.replan;
      p["radius_scale"] = v.radius_scale;
      p["paper_verification"] = verification_json(verify_status_of(v.paper_check.proof), v.paper_check, "");
    }
    if (!plan.replan_cuts.empty()) {
      json cuts = json::array();
      for (const Diagonal& d : plan.replan_cuts) cuts.push_back({d.a, d.b});
      p["replan_diagonals"] = cuts;
    }
  }
  if (r.cut) renumber(p, r.cut->origin);
  if (r.frame_exponent != 0) unframe(p, r.frame_exponent);
  return p;
}

/// Cell i of the report, in the input's numbering and frame.
json cell_json(const Report& r, std::size_t i) {
  const MergedCell& c = r.cells[i];
  json guards = json::array();
  for (const GuardCell& g : c.guards) guards.push_back(guard_cell_json(g));
  const VerifyStatus status = verify_status_of(c.check.proof);
  json c_json = {{"id", i},
                   {"pieces", c.pieces},
                   {"vertices", c.vertices},
                   {"plan", c.guards.size() > 1 ? "split"
                            : c.guards.at(0).kind == GuardKind::kStatic ? "static"
                                                                        : "mobile"},
                   {"guards", guards},
                   {"speed_ratio", c.speed_ratio},
                   {"verification", {{"status", verify_status_name(status)},
                                     {"certificate", {{"subcells", c.check.subcells}}}}}};
  if (r.cut) renumber(c_json, r.cut->origin);
  if (r.frame_exponent != 0) unframe(c_json, r.frame_exponent);
  return c_json;
}

/// Vertex i of the outer ring, in the input's frame.
json polygon_point(const Report& r, std::size_t i) {
  json p = point_json((r.cut ? r.cut->outer : r.polygon.vertices)[i]);
  if (r.frame_exponent != 0) scale_numbers(p, -r.frame_exponent);
  return p;
}

std::size_t polygon_size(const Report& r) { return (r.cut ? r.cut->outer : r.polygon.vertices).size(); }

/// Cut diagonal k of the partition, in the input's numbering.
json cut_diagonal(const Report& r, std::size_t k) {
  const Diagonal& d = r.partition.cuts[k];
  json j = {d.a, d.b};
  if (r.cut) map_indices(j, r.cut->origin);
  return j;
}

/// Everything but the lists that grow with the plan: the outer ring, the cut diagonals, the pieces
/// and the cells are null placeholders (`lean`, for a summary that drops them: empty, and no
/// holes either).
json report_head(const Report& r, bool lean = false) {
  json out;
  out["schema"] = "guardspeed-report/1";
  out["input"] = {{"path", r.path},
                  {"format", format_name(r.format)},
                  {"n", r.cut ? r.cut->input_vertices() : r.polygon.size()},
                  {"holes", r.holes}};
  if (!r.plan_name.empty()) {
    json input = {{"path", r.path}, {"plan", r.plan_name}};
    for (auto it = out["input"].begin(); it != out["input"].end(); ++it)
      if (it.key() != "path") input[it.key()] = it.value();
    out["input"] = std::move(input);
  }
  if (!r.polygon.notes.empty()) out["input"]["notes"] = r.polygon.notes;
  if (!r.units.empty()) out["input"]["units"] = r.units;
  if (!r.crs.empty()) out["input"]["crs"] = r.crs;
  // Streamed by write_json (polygon_point), filled by report_to_json; empty for a summary.
  out["polygon"] = lean ? json::array() : json(nullptr);
  out["holes"] = json::array();
  json hole_cuts = json::array();
  if (r.cut) {
    for (const auto& hole : r.cut->holes)
      if (!lean) out["holes"].push_back(ring_json(hole));
    for (const Diagonal& d : r.cut->cuts) hole_cuts.push_back({d.a, d.b});
  }
  out["hole_cuts"] = hole_cuts;
  if (r.cut) out["hole_loops"] = {{"cuts", r.cut->choice == HoleCuts::kShortest ? "shortest" : "longest"},
                                  {"pieces_on_loops", std::count(r.loop_pieces.begin(), r.loop_pieces.end(), 1)},
                                  {"mobile_made_static", r.loop_static_pieces},
                                  {"wrap_splits", r.wrap_splits}};
  out["evader_speed"] = r.evader_speed;
  out["partition_rule"] = partition_rule_name(r.rule);
  if (!r.rule_trials.empty()) {
    nlohmann::json trials = nlohmann::json::array();
    for (const RuleTrial& t : r.rule_trials)
      trials.push_back({{"rule", partition_rule_name(t.rule)},
                        {"guards_total", t.guards_total},
                        {"speed_ratio", t.speed_ratio},
                        {"proved", t.proved}});
    out["partition_rule_trials"] = trials;
  }
  int counts[3] = {0, 0, 0};
  for (const PiecePlan& plan : r.plans) ++counts[static_cast<int>(plan.plan)];
  out["pieces"] = nullptr;  // streamed by write_json, filled by report_to_json (piece_json)
  out["cut_diagonals"] = lean ? json::array() : json(nullptr);  // streamed likewise (cut_diagonal)
  out["plans"] = {{"static", counts[0]}, {"mobile", counts[1]}, {"split", counts[2]}};
  out["solver"] = solvers::solver_name(r.solver);
  out["speed_ratio"] = r.speed_ratio;
  out["guard_speed"] = mul_up(r.speed_ratio, r.evader_speed);  // rounded up: never below V_e x speed_ratio
  if (!r.units.empty()) out["speed_unit"] = r.units + "/s";
  out["guards_total"] = r.guards_total;
  out["plan_kind"] = r.plan_kind();
  out["cell_guards_total"] = r.cell_guards_total;
  if (r.static_cover || !r.cover_note.empty()) out["static_cover"] = static_cover_json(r);
  out["partition_guards_total"] = r.cells.empty() ? r.guards_total : r.partition_guards_total;
  if (!r.cells.empty()) {
    out["cells"] = nullptr;  // streamed by write_json, filled by report_to_json (cell_json)
    out["merge"] = {{"method", merge_method_name(r.merge)},
                    {"speed_cap", r.speed_cap},
                    {"partition_speed_ratio", r.partition_speed_ratio},
                    {"candidates", r.merge_candidates}};
  }
  out["paper_speed_ratio"] = r.paper_speed_ratio;
  out["paper_guards_total"] = r.paper_guards_total;
  out["verification"] = {{"proved", r.count(VerifyStatus::kProved)},
                         {"failed", r.count(VerifyStatus::kFailed)},
                         {"unproved", r.count(VerifyStatus::kUnproved)},
                         {"skipped", r.count(VerifyStatus::kSkipped)},
                         {"replanned", r.replanned()},
                         {"handover", r.count(VerifyStatus::kSkipped) == static_cast<int>(r.plans.size())
                                          ? json(nullptr)
                                          : r.handover.empty() ? json("proved") : json(r.handover)}};
  out["bounds"] = {{"chvatal", r.chvatal_bound}, {"holes_cut", r.holes_cut_bound}, {"holes_static", r.holes_static_bound}};
  if (r.static_cover && r.static_cover->verdict == cover::CoverVerdict::kProved) {
    // A certified lower bound for static guards, and how far the static cover can be from it.
    out["bounds"]["static_lower"] = r.static_cover->lower_bound();
    if (r.static_cover->mobile_cells.empty() && r.static_cover->patrols.empty())  // a gap only means something for an all-static cover
      out["bounds"]["static_gap"] = static_cast<int>(r.static_cover->guards.size()) - r.static_cover->lower_bound();
  }
  if (r.cut) {
    for (const char* key : {"pieces", "cells"})
      if (out.contains(key)) renumber(out[key], r.cut->origin);
  }
  if (r.rule == PartitionRule::kOrthogonal) {
    out["bounds"]["orthogonal"] = r.orthogonal_bound;  // floor(n/4)
    out["quadrilaterals"] = r.quadrilaterals;
  }
  if (r.frame_exponent != 0) {
    for (const char* key : {"polygon", "holes", "pieces", "cells", "static_cover"})
      if (out.contains(key)) {
        json wrapped = {{key, out[key]}};
        unframe(wrapped, r.frame_exponent);
        out[key] = wrapped[key];
      }
    out["input"]["frame_exponent"] = r.frame_exponent;
  }
  out["timings_ms"] = {{"read", r.timings.read_ms},
                       {"triangulate", r.timings.triangulate_ms},
                       {"partition", r.timings.partition_ms},
                       {"analyse", r.timings.analyse_ms},
                       {"plan", r.timings.plan_ms},
                       {"verify", r.timings.verify_ms},
                       {"merge", r.timings.merge_ms},
                       {"cover", r.timings.cover_ms}};
  return out;
}

json report_to_json(const Report& r) {
  json out = report_head(r);
  json polygon = json::array(), cuts = json::array();
  for (std::size_t i = 0; i < polygon_size(r); ++i) polygon.push_back(polygon_point(r, i));
  for (std::size_t k = 0; k < r.partition.cuts.size(); ++k) cuts.push_back(cut_diagonal(r, k));
  out["polygon"] = std::move(polygon);
  out["cut_diagonals"] = std::move(cuts);
  json pieces = json::array();
  for (std::size_t k = 0; k < r.plans.size(); ++k) pieces.push_back(piece_json(r, k));
  out["pieces"] = std::move(pieces);
  if (out.contains("cells")) {
    json cells = json::array();
    for (std::size_t i = 0; i < r.cells.size(); ++i) cells.push_back(cell_json(r, i));
    out["cells"] = std::move(cells);
  }
  return out;
}

namespace {

/// `text` (a value dumped with indent 1) as it reads `depth` levels down.
std::string indented(const std::string& text, int depth) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (const char c : text) {
    out += c;
    if (c == '\n') out.append(static_cast<std::size_t>(depth), ' ');
  }
  return out;
}

/// A streamed array at depth 1: element by element, each made and dumped on its own.
template <class Make>
void stream_array(std::ostream& out, std::size_t count, Make&& make) {
  if (count == 0) {
    out << "[]";
    return;
  }
  out << "[\n";
  for (std::size_t i = 0; i < count; ++i) {
    check_stop();
    out << "  " << indented(make(i).dump(1), 2) << (i + 1 < count ? ",\n" : "\n");
  }
  out << " ]";
}

}  // namespace

ReportDetail parse_report_detail(const std::string& name) {
  if (name == "full") return ReportDetail::kFull;
  if (name == "cells") return ReportDetail::kCells;
  if (name == "summary") return ReportDetail::kSummary;
  throw Error("unknown --report '" + name + "' (full, cells, summary)");
}

void write_json(const Report& r, std::ostream& out, ReportDetail detail) {
  // The same bytes as report_to_json(r).dump(1), but the pieces and cells, which grow with the
  // plan, are made and written one at a time: memory stays that of the largest one.
  json head = report_head(r, detail == ReportDetail::kSummary);
  if (detail != ReportDetail::kFull) {
    head["detail"] = detail == ReportDetail::kCells ? "cells" : "summary";
    head["counts"] = {{"pieces", r.plans.size()}, {"cells", r.cells.size()}, {"cut_diagonals", r.partition.cuts.size()}};
    for (const char* key : {"pieces", "cut_diagonals", "quadrilaterals"}) head.erase(key);
    if (detail == ReportDetail::kSummary) {
      for (const char* key : {"polygon", "holes", "hole_cuts", "cells"}) head.erase(key);
      if (head.contains("static_cover"))
        for (const char* key : {"guards", "lower_bound_witnesses"}) head["static_cover"].erase(key);
    }
  }
  out << "{";
  bool first = true;
  for (auto it = head.begin(); it != head.end(); ++it) {
    out << (first ? "\n " : ",\n ") << json(it.key()).dump() << ": ";
    first = false;
    if (it.key() == "polygon" && it.value().is_null())
      stream_array(out, polygon_size(r), [&](std::size_t i) { return polygon_point(r, i); });
    else if (it.key() == "cut_diagonals" && it.value().is_null())
      stream_array(out, r.partition.cuts.size(), [&](std::size_t k) { return cut_diagonal(r, k); });
    else if (it.key() == "pieces" && it.value().is_null())
      stream_array(out, r.plans.size(), [&](std::size_t k) { return piece_json(r, k); });
    else if (it.key() == "cells" && it.value().is_null())
      stream_array(out, r.cells.size(), [&](std::size_t i) { return cell_json(r, i); });
    else
      out << indented(it.value().dump(1), 1);
  }
  out << "\n}\n";
}

}  // namespace guardspeed
