#include "report/write_certificate.h"

#include <filesystem>

#include "geometry/exact_geometry.h"
#include "io/read_polygon.h"
#include "merge/merge_cells.h"
#include "partition/partition.h"
#include "strategy/prove_strategy.h"
#include "strategy/strategy.h"
#include "version.h"

namespace guardspeed {

namespace {

using json = nlohmann::ordered_json;

/// An exact point as two rational strings ("p/q" or "p").
json exact_json(const Point& p) { return json::array({p.x.get_str(), p.y.get_str()}); }

json exact_ring(const std::vector<Point>& ring) {
  json out = json::array();
  for (const Point& p : ring) out.push_back(exact_json(p));
  return out;
}

/// The ring turns straight back somewhere (a side folding back along the one before it, as a
/// pocket does where it runs along a wall and back).
bool folds(const std::vector<Point>& ring) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n && n >= 3; ++i) {
    const Point &a = ring[(i + n - 1) % n], &b = ring[i], &c = ring[(i + 1) % n];
    const Rational ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
    if (ux * vy - uy * vx == 0 && ux * vx + uy * vy < 0) return true;
  }
  return false;
}

}  // namespace

json certificate_to_json(const Report& report, const ProofOptions& options_in) {
  ProofOptions options = options_in;
  options.keep_certificate = true;
  json cells = json::array();
  for (const GuardCell& c : guard_cells(report)) {
    const CellStrategy s(c);
    const CellProof proof = prove_cell(s, options);
    // The cell's sides that are not polygon sides: diagonals (or hole cuts), shared with a neighbour.
    json diagonals = json::array();
    const int n = static_cast<int>(report.polygon.vertices.size());
    for (std::size_t i = 0; i < c.vertices.size(); ++i) {
      const int a = c.vertices[i], b = c.vertices[(i + 1) % c.vertices.size()];
      if (b != (a + 1) % n) diagonals.push_back({a, b});
    }
    json cell = {{"piece", c.piece},
                 {"part", c.part},
                 {"pieces", c.pieces.empty() ? std::vector<int>{c.piece} : c.pieces},
                 {"vertices", c.vertices},
                 {"diagonals", diagonals},
                 {"ring", exact_ring(c.ring)},
                 {"kind", c.kind == GuardKind::kStatic ? "static" : "mobile"},
                 {"speed_ratio", c.speed_ratio},
                 {"verdict", proof_verdict_name(proof.verdict)},
                 {"reason", proof.reason.empty() ? json(nullptr) : json(proof.reason)}};
    if (report.cut) {  // with holes: does the cell lie on a loop round a hole (its guard must not move)?
      bool loop = false;
      for (int p : c.pieces.empty() ? std::vector<int>{c.piece} : c.pieces)
        loop |= p < static_cast<int>(report.loop_pieces.size()) && report.loop_pieces[p];
      cell["on_hole_loop"] = loop;
    }
    if (c.kind == GuardKind::kStatic) {
      cell["guard"] = exact_json(c.position);
      cell["test"] = "kernel: the guard is on the inner side of (or on) every edge's line";
    } else {
      cell["hub"] = exact_json(c.roadmap.hub);
      json spokes = json::array();
      for (std::size_t j = 0; j < c.roadmap.spokes.size(); ++j) {
        const Shadow& sh = s.shadows()[j];
        spokes.push_back({{"corner", c.roadmap.spokes[j].corner},
                          {"path", exact_ring(c.roadmap.spokes[j].path.points)},
                          {"length", s.spoke_length(static_cast<int>(j))},
                          {"length_upper", path_length_up(c.roadmap.spokes[j].path.points)},
                          {"radius", c.radii[j]},
                          {"ray", exact_ring({sh.corner, sh.end})},
                          {"degenerate_ray", sh.corner == sh.end},
                          {"pocket", exact_ring(sh.pocket)},
                          {"pocket_folds", folds(sh.pocket)}});
      }
      cell["spokes"] = spokes;
      std::vector<double> upper;
      for (const Spoke& sp : c.roadmap.spokes) upper.push_back(path_length_up(sp.path.points));
      cell["lipschitz"] = proof.lipschitz;
      cell["test"] = "each sub-cell: the convex hull of its triangle and each of its guard sets lies in the cell";
      // How each pair of zones is settled: rays at least r_a + r_b apart, or leaf by leaf.
      json pairs = json::array();
      for (const ZonePair& z : proof.zone_pairs)
        pairs.push_back({{"zones", {z.a, z.b}},
                         {"squared_distance", z.squared_distance.get_str()},
                         {"settled", z.overlapping ? "leaf by leaf" : "apart"}});
      cell["zone_pairs"] = pairs;
      json leaves = json::array();
      for (const ProofSubcell& leaf : proof.certificate) {
        json groups = json::array(), tags = json::array(), zones = json::array();
        for (const std::vector<Point>& g : leaf.guard) groups.push_back(exact_ring(g));
        for (const GuardSetTag& t : leaf.tags) {
          if (t.kind == GuardSetTag::kHub) tags.push_back({{"kind", "hub"}});
          else if (t.kind == GuardSetTag::kSpokeEnd) tags.push_back({{"kind", "spoke end"}, {"spoke", t.spoke}});
          else tags.push_back({{"kind", "stretch"}, {"spoke", t.spoke}, {"leg", t.leg}});
        }
        for (const LeafZone& z : leaf.zones) {
          // A stretch to the spoke's end is recorded to an upper bound of its exact length (the
          // prover's arc lengths are doubles, whose total may fall an ulp short of it).
          const double to = z.along1 >= s.spoke_length(z.spoke) ? upper.at(z.spoke) : z.along1;
          zones.push_back({{"spoke", z.spoke}, {"delta", {z.delta_lo, z.delta_hi}}, {"along", {z.along0, to}}});
        }
        json record = {{"triangle", exact_ring({leaf.triangle.begin(), leaf.triangle.end()})},
                       {"guard", groups},
                       {"tags", tags},
                       {"region", leaf.region},
                       {"zones", zones}};
        if (!leaf.separations.empty()) {
          json separations = json::array();
          for (const ZoneSeparation& z : leaf.separations)
            separations.push_back({{"zones", {z.a, z.b}}, {"line", exact_ring({z.p, z.q})}});
          record["separations"] = separations;
        }
        leaves.push_back(std::move(record));
      }
      cell["subcells"] = leaves;
    }
    if (proof.counterexample) {
      cell["counterexample"] = exact_json(*proof.counterexample);
      cell["counterexample_guard"] = exact_json(*proof.counterexample_guard);
    }
    cells.push_back(cell);
  }
  std::error_code ec;
  const std::string name = std::filesystem::path(report.path).filename().string();
  json out = {{"schema", "guardspeed-certificate/3"},
              {"version", GUARDSPEED_VERSION},
              {"input", {{"path", report.path}, {"name", name}, {"format", format_name(report.format)},
                         {"sha256", report.polygon.sha256}}},
              {"options", {{"evader_speed", report.evader_speed},
                           {"partition_rule", partition_rule_name(report.rule)},
                           {"merge", merge_method_name(report.merge)},
                           {"speed_cap", report.speed_cap},
                           {"plan_kind", report.plan_kind()}}},
              {"guards_total", report.guards_total},
              {"speed_ratio", report.speed_ratio},
              {"polygon", exact_ring(report.polygon.vertices)},
              {"handover", report.handover.empty() ? json("proved") : json(report.handover)},
              {"cells", cells}};
  if (!report.plan_name.empty()) {  // one plan of a file of many: the checker picks it by this name
    out["input"]["plan"] = report.plan_name;
    if (!report.plan_name_field.empty()) out["input"]["name_field"] = report.plan_name_field;
  }
  if (report.static_cover && report.static_cover->verdict == cover::CoverVerdict::kProved) {
    const cover::StaticCover& c = *report.static_cover;
    json pieces = json::array();
    for (const cover::CoverPiece& p : c.pieces) {
      pieces.push_back({{"polygon", exact_ring(p.polygon)}, {"guard", p.guard}, {"triangle", p.triangle}});
      if (p.patrol >= 0) pieces.back()["patrol"] = p.patrol, pieces.back()["way"] = p.end;
    }
    json patrols = json::array();
    for (const cover::Patrol& q : c.patrols)
      patrols.push_back({{"a", exact_json(q.a)}, {"b", exact_json(q.b)}, {"speed_ratio", q.speed_ratio},
                         {"private_witness", exact_json(q.private_witness)}});
    out["static_cover"] = {
        {"delivered", report.cover_delivered},
        {"test", "each piece is convex, lies in its triangle, and the convex hull of the piece and its guard lies in "
                 "the floor; the pieces of a triangle have disjoint interiors and add up to its area"},
        {"guards", exact_ring(c.guards)},
        {"triangles", c.triangles},
        {"pieces", pieces},
        {"patrols", patrols},
        {"private_witnesses", exact_ring(c.private_witness)},
        {"lower_bound_witnesses", exact_ring(c.lower_bound_witnesses)},
        {"check", report.cover_check.empty() ? json("passed") : json(report.cover_check)}};
    // A mixed plan's mobile cells: each an entry of `cells` (guard cells in order) and the
    // triangles it consists of; the static guards' pieces cover every other triangle.
    json mobile = json::array();
    for (std::size_t k = 0; k < c.mobile_cells.size() && report.cover_delivered; ++k) {
      const int id = report.cover_mobile_cells.at(k);
      int first = 0;
      for (int i = 0; i < id; ++i) first += static_cast<int>(report.cells.at(i).guards.size());
      mobile.push_back({{"cell", first}, {"triangles", c.mobile_cell_triangles.at(k)}});
    }
    out["static_cover"]["mobile_cells"] = mobile;
    if (!report.cut) out["holes"] = json::array();
  }
  // Exact coordinates of the stages' frame: the input's times 2^frame_exponent (a similar plan).
  if (report.frame_exponent != 0) out["frame_exponent"] = report.frame_exponent;
  if (report.cut) {  // with holes `polygon` is the cut polygon the cells index; the rings beside it
    out["outer"] = exact_ring(report.cut->outer);
    json holes = json::array();
    for (const auto& hole : report.cut->holes) holes.push_back(exact_ring(hole));
    out["holes"] = holes;
    out["origin"] = report.cut->origin;
    // Each cut: the two sides of the cut polygon that run along it, one each way.
    json cuts = json::array();
    for (const auto& sides : report.cut->cut_sides) cuts.push_back({sides[0], sides[1]});
    out["hole_cuts"] = cuts;
  }
  return out;
}

void write_certificate(const Report& report, const ProofOptions& options, std::ostream& out) {
  out << certificate_to_json(report, options).dump(1) << '\n';
}

}  // namespace guardspeed
