#include "report/write_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "geometry/exact_geometry.h"
#include "report/svg_layout.h"
#include "report/xml_text.h"
#include "strategy/plan_guards.h"
#include "strategy/strategy.h"

namespace guardspeed {

namespace {

constexpr double kDrawing = 1000;  // drawing area, px (longest side)
constexpr double kMargin = 20;

struct Frame {
  double minx, maxy, scale;
  PointD map(const PointD& d) const {
    return {kMargin + (d.x - minx) * scale, kMargin + (maxy - d.y) * scale};
  }
  PointD map(const Point& p) const { return map(to_double(p)); }
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

template <class P>
std::string points_attr(const Frame& f, const std::vector<P>& ring) {
  std::string s;
  for (const P& p : ring) {
    const PointD d = f.map(p);
    s += fmt(d.x) + "," + fmt(d.y) + " ";
  }
  if (!s.empty()) s.pop_back();
  return s;
}

/// A colour per piece: hues spaced by the golden angle, so neighbours differ.
std::string piece_colour(int k) {
  const double hue = std::fmod(k * 137.508, 360.0);
  return "hsl(" + fmt(hue) + ",65%,62%)";
}

/// A proved speed for the legend: 4 significant digits, rounded up.
std::string fmt_ratio(double v) { return format_up("%.4g", v); }

/// The scale bar: a round length of at most 160 px in the input's units (the stages' frame is
/// the input's times 2^frame_exponent).
void add_scale_bar(SvgLegend& legend, const Report& r, double px_per_frame_unit) {
  const double px_per_unit = std::ldexp(px_per_frame_unit, r.frame_exponent);
  if (!(px_per_unit > 0) || !std::isfinite(px_per_unit)) return;
  const double length = round_length_below(160 / px_per_unit);
  legend.scale_bar(length * px_per_unit, length, unit_label(r.units));
}

/// The picture: `body` drawn in the frame's drawing area (`dw` x `dh` px with margins), the
/// legend to its right; the picture is as wide and tall as both need.
void emit_svg(std::ostream& out, const std::string& title, double dw, double dh, const std::string& body,
              const SvgLegend& legend) {
  const double width = dw + 2 * kMargin + legend.width() + kMargin;
  const double height = std::max(dh + 2 * kMargin, legend.height() + 2 * kMargin);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width) << "\" height=\"" << fmt(height)
      << "\" viewBox=\"0 0 " << fmt(width) << " " << fmt(height) << "\" font-family=\"sans-serif\">\n";
  out << "<title>" << xml_escape(title) << "</title>\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << body;
  legend.draw(out, dw + 2 * kMargin, kMargin);
  out << "</svg>\n";
}

std::string file_name(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }


template <class P>
void draw_ring(std::ostream& out, const Frame& f, const std::vector<P>& ring,
               const std::string& style) {
  if (ring.size() >= 3)
    out << "<polygon points=\"" << points_attr(f, ring) << "\" " << style << "/>\n";
  else if (ring.size() == 2)
    out << "<polyline points=\"" << points_attr(f, ring) << "\" " << style << "/>\n";
  else if (ring.size() == 1) {
    const PointD d = f.map(ring[0]);
    out << "<circle cx=\"" << fmt(d.x) << "\" cy=\"" << fmt(d.y) << "\" r=\"2\" " << style << "/>\n";
  }
}

void draw_segment(std::ostream& out, const Frame& f, const Point& a, const Point& b,
                  const std::string& style) {
  const PointD p = f.map(a), q = f.map(b);
  out << "<line x1=\"" << fmt(p.x) << "\" y1=\"" << fmt(p.y) << "\" x2=\"" << fmt(q.x)
      << "\" y2=\"" << fmt(q.y) << "\" " << style << "/>\n";
}

}  // namespace

/// The delivered static cover: each guard's share of the proof in its colour, the guards, and the
/// lower bound's witnesses (no one point sees two of them).
void write_cover_svg(const Report& r, std::ostream& picture) {
  const cover::StaticCover& c = *r.static_cover;
  const auto& v = r.cut ? r.cut->outer : r.polygon.vertices;
  const auto [minx, miny, maxx, maxy] = bounding_box(v);
  const double span = std::max(maxx - minx, maxy - miny);
  const Frame f{minx, maxy, span > 0 ? kDrawing / span : 1.0};
  const int g = static_cast<int>(c.guards.size());
  const double mark = g > 300 ? 2.0 : g > 60 ? 3.0 : 4.5;
  std::ostringstream out;
  out << "<g id=\"cover-pieces\" stroke=\"none\">\n";
  for (const cover::CoverPiece& p : c.pieces)
    draw_ring(out, f, p.polygon,
              "fill=\"" + piece_colour(c.holder(p)) + "\" fill-opacity=\"0.55\"");
  // Patrols: the segment its guard keeps to, nearest the intruder.
  out << "</g>\n<g id=\"patrols\">\n";
  for (const cover::Patrol& q : c.patrols) {
    const PointD a = f.map(q.a), b = f.map(q.b);
    out << "<line x1=\"" << fmt(a.x) << "\" y1=\"" << fmt(a.y) << "\" x2=\"" << fmt(b.x) << "\" y2=\"" << fmt(b.y)
        << "\" stroke=\"#1b5e20\" stroke-width=\"" << fmt(mark * 0.8) << "\" stroke-linecap=\"round\"/>\n";
  }
  // A mixed plan's mobile cells: their guards hold them (the cell plan's roadmaps).
  out << "</g>\n<g id=\"mobile-cells\">\n";
  for (int id : r.cover_mobile_cells) {
    const MergedCell& m = r.cells.at(id);
    draw_ring(out, f, cycle_points(r.polygon.vertices, m.vertices),
              "fill=\"#c00000\" fill-opacity=\"0.12\" stroke=\"#c00000\" stroke-width=\"1.6\" stroke-dasharray=\"5,2\"");
    for (const GuardCell& g : m.guards) {
      for (const Spoke& sp : g.roadmap.spokes) {
        std::string pts;
        for (const Point& q : sp.path.points) {
          const PointD d = f.map(q);
          pts += fmt(d.x) + "," + fmt(d.y) + " ";
        }
        out << "<polyline points=\"" << pts << "\" fill=\"none\" stroke=\"#e65100\" stroke-width=\"1.6\"/>\n";
      }
      const PointD h = f.map(g.roadmap.hub);
      out << "<polygon points=\"" << fmt(h.x) << "," << fmt(h.y - mark) << " " << fmt(h.x + mark) << "," << fmt(h.y) << " "
          << fmt(h.x) << "," << fmt(h.y + mark) << " " << fmt(h.x - mark) << "," << fmt(h.y) << "\" fill=\"#b71c1c\"/>\n";
    }
  }
  out << "</g>\n<g id=\"boundary\">\n";
  draw_ring(out, f, v, "fill=\"none\" stroke=\"black\" stroke-width=\"1.2\"");
  if (r.cut)
    for (const auto& hole : r.cut->holes) draw_ring(out, f, hole, "fill=\"#9a9a9a\" stroke=\"black\" stroke-width=\"1.2\"");
  out << "</g>\n<g id=\"lower-bound-witnesses\" stroke=\"#d00000\" stroke-width=\"1.2\">\n";
  for (const Point& w : c.lower_bound_witnesses) {
    const PointD d = f.map(w);
    const double k = mark * 0.7;
    out << "<path d=\"M" << fmt(d.x - k) << "," << fmt(d.y - k) << " L" << fmt(d.x + k) << "," << fmt(d.y + k) << " M"
        << fmt(d.x - k) << "," << fmt(d.y + k) << " L" << fmt(d.x + k) << "," << fmt(d.y - k) << "\"/>\n";
  }
  out << "</g>\n<g id=\"static-guards\" stroke=\"white\" stroke-width=\"0.8\">\n";
  for (int i = 0; i < g; ++i) {
    const PointD d = f.map(c.guards[i]);
    out << "<rect x=\"" << fmt(d.x - mark) << "\" y=\"" << fmt(d.y - mark) << "\" width=\"" << fmt(2 * mark)
        << "\" height=\"" << fmt(2 * mark) << "\" fill=\"#0d47a1\"/>\n";
  }
  out << "</g>\n";
  SvgLegend legend;
  legend.title(file_name(r.path));
  const bool mixed = std::string(r.plan_kind()) == "mixed";
  const std::string facts[] = {mixed ? "mixed: " + std::to_string(g) + " static + " +
                                           std::to_string(r.cover_mobile_cells.size() + c.patrols.size()) + " mobile"
                                     : "the static cover: " + std::to_string(g) + " guards",
                               mixed ? "V_g*/V_e " + fmt_ratio(r.speed_ratio) + "; static >= " +
                                           std::to_string(c.lower_bound())
                                     : "lower bound " + std::to_string(c.lower_bound()) + " (gap " +
                                           std::to_string(g - c.lower_bound()) + ")",
                               "the cell plan: " + std::to_string(r.cell_guards_total) + " guards",
                               std::string(r.proved() ? "proved" : "NOT proved") + " by " +
                                   std::to_string(c.pieces.size()) + " convex pieces",
                               mixed ? (c.patrols.empty() ? "mobile guards in the dashed cells"
                                                          : "mobile guards in dashed cells and on green segments")
                                     : "guard speed 0 (every guard static)"};
  for (const std::string& line : facts) legend.fact(line);
  auto entry = [&legend](const std::string& swatch, const std::string& label) { legend.entry(swatch, label); };
  entry("<rect x=\"5\" y=\"-3\" width=\"8\" height=\"8\" fill=\"#0d47a1\"/>", "static guard");
  if (!c.patrols.empty())
    entry("<line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"#1b5e20\" stroke-width=\"3\"/>",
          "patrol: at the point of the segment nearest the intruder");
  entry("<rect x=\"0\" y=\"-5\" width=\"18\" height=\"12\" fill=\"" + piece_colour(1) + "\" fill-opacity=\"0.55\"/>",
        "what one guard is proved to see");
  entry("<path d=\"M4,-4 L14,6 M4,6 L14,-4\" stroke=\"#d00000\" stroke-width=\"1.2\"/>",
        "lower bound: no point sees two");
  if (r.cut) entry("<rect x=\"0\" y=\"-5\" width=\"18\" height=\"12\" fill=\"#9a9a9a\" stroke=\"black\"/>", "hole");
  if (mixed) {
    entry("<rect x=\"0\" y=\"-5\" width=\"18\" height=\"12\" fill=\"#c00000\" fill-opacity=\"0.12\" stroke=\"#c00000\" "
          "stroke-dasharray=\"5,2\"/>",
          "cell held by a mobile guard");
    entry("<polygon points=\"9,-5 15,1 9,7 3,1\" fill=\"#b71c1c\"/>", "its hub");
    entry("<line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"#e65100\" stroke-width=\"1.6\"/>", "its spokes");
  }
  entry("<line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"black\" stroke-width=\"1.2\"/>", "wall");
  add_scale_bar(legend, r, f.scale);
  emit_svg(picture, "guardspeed: " + r.path + " (static cover)", (maxx - minx) * f.scale, (maxy - miny) * f.scale,
           out.str(), legend);
}

void write_svg(const Report& r, std::ostream& picture) {
  if (r.cover_delivered && r.static_cover) {
    write_cover_svg(r, picture);
    return;
  }
  const auto& v = r.polygon.vertices;
  const auto [minx, miny, maxx, maxy] = bounding_box(v);
  const double span = std::max(maxx - minx, maxy - miny);
  const Frame f{minx, maxy, span > 0 ? kDrawing / span : 1.0};
  const int n = r.polygon.size();
  // Marks shrink a little on very large plans so they do not cover the pieces.
  const double mark = n > 1000 ? 1.6 : n > 200 ? 2.4 : 3.5;
  std::ostringstream out;
  out << "<g id=\"pieces\">\n";
  for (std::size_t k = 0; k < r.partition.pieces.size(); ++k) {
    const std::vector<Point> ring = [&] {
      std::vector<Point> pts;
      for (int i : r.partition.pieces[k].vertices) pts.push_back(v[i]);
      return pts;
    }();
    const bool mobile = std::any_of(r.plans[k].guards.begin(), r.plans[k].guards.end(),
                                    [](const Guard& g) { return g.kind == GuardKind::kMobile; });
    draw_ring(out, f, ring,
              "fill=\"" + piece_colour(static_cast<int>(k)) + "\" fill-opacity=\"0.45\" stroke=\"" +
                  (mobile ? std::string("#c00000") : std::string("#555")) + "\" stroke-width=\"" +
                  (mobile ? "1.6" : "0.5") + "\"" + (mobile ? " stroke-dasharray=\"5,2\"" : ""));
  }
  out << "</g>\n<g id=\"star-regions\">\n";
  for (const PiecePlan& plan : r.plans)
    for (const StarRegion& s : plan.geometry.star_regions)
      draw_ring(out, f, s.boundary,
                "fill=\"#ff9900\" fill-opacity=\"0.12\" stroke=\"#ff9900\" stroke-opacity=\"0.6\" "
                "stroke-width=\"0.4\"");
  out << "</g>\n<g id=\"kernels\">\n";
  for (const PiecePlan& plan : r.plans) {
    if (plan.plan == PlanKind::kSplit) {
      for (const PiecePart& part : plan.parts)
        draw_ring(out, f, part.geometry.kernel,
                  "fill=\"#2e9e44\" fill-opacity=\"0.35\" stroke=\"#1b6b2c\" stroke-width=\"0.7\"");
    } else {
      draw_ring(out, f, plan.geometry.kernel,
                "fill=\"#2e9e44\" fill-opacity=\"0.35\" stroke=\"#1b6b2c\" stroke-width=\"0.7\"");
    }
  }
  out << "</g>\n<g id=\"boundary\">\n";
  if (r.cut) {  // holes: the outer ring, each hole filled grey, the cuts that opened them dashed
    draw_ring(out, f, r.cut->outer, "fill=\"none\" stroke=\"black\" stroke-width=\"1.2\"");
    for (const auto& hole : r.cut->holes)
      draw_ring(out, f, hole, "fill=\"#9a9a9a\" stroke=\"black\" stroke-width=\"1.2\"");
    out << "</g>\n<g id=\"hole-cuts\">\n";
    for (const auto& sides : r.cut->cut_sides)
      draw_segment(out, f, v[sides[0]], v[(sides[0] + 1) % v.size()],
                   "stroke=\"#0050c8\" stroke-width=\"1.4\" stroke-dasharray=\"2,2\"");
  } else {
    draw_ring(out, f, v, "fill=\"none\" stroke=\"black\" stroke-width=\"1.2\"");
  }
  if (!r.quadrilaterals.empty()) {  // the orthogonal rule: the quadrilaterals' inner sides
    out << "</g>\n<g id=\"quadrilaterals\">\n";
    const int n = static_cast<int>(v.size());
    for (const auto& q : r.quadrilaterals)
      for (int s = 0; s < 4; ++s) {
        const int a = q[s], b = q[(s + 1) % 4];
        if (a < b && (b - a) % n != 1 && !(a == 0 && b == n - 1))
          draw_segment(out, f, v[a], v[b], "stroke=\"#7a8bbf\" stroke-width=\"0.5\" stroke-opacity=\"0.7\"");
      }
  }
  out << "</g>\n<g id=\"cut-diagonals\">\n";
  for (const Diagonal& d : r.partition.cuts)
    draw_segment(out, f, v[d.a], v[d.b], "stroke=\"#1f3fbf\" stroke-width=\"1\" stroke-dasharray=\"4,3\"");
  for (const PiecePlan& plan : r.plans)
    if (plan.split)
      draw_segment(out, f, v[plan.split->a], v[plan.split->b],
                   "stroke=\"#8e24aa\" stroke-width=\"1.4\" stroke-dasharray=\"2,2\"");
  out << "</g>\n<g id=\"reflex-vertices\" fill=\"#d01010\">\n";
  for (const PiecePlan& plan : r.plans)
    for (int i : plan.geometry.reflex) {
      const PointD d = f.map(v[i]);
      out << "<circle cx=\"" << fmt(d.x) << "\" cy=\"" << fmt(d.y) << "\" r=\"" << fmt(mark * 0.6)
          << "\"/>\n";
    }
  // The delivered plan's cells: unions of pieces held by one guard, outlined.
  out << "</g>\n<g id=\"cells\" fill=\"none\" stroke=\"#111\" stroke-width=\"2.2\" stroke-opacity=\"0.8\">\n";
  for (const MergedCell& c : r.cells)
    if (c.merged()) draw_ring(out, f, cycle_points(v, c.vertices), "");
  const std::vector<GuardCell> cells = guard_cells(r);
  out << "</g>\n<g id=\"static-guards\" fill=\"#0d47a1\" stroke=\"white\" stroke-width=\"0.8\">\n";
  for (const GuardCell& g : cells)
    if (g.kind == GuardKind::kStatic) {
      const PointD d = f.map(g.position);
      out << "<rect x=\"" << fmt(d.x - mark) << "\" y=\"" << fmt(d.y - mark) << "\" width=\"" << fmt(2 * mark)
          << "\" height=\"" << fmt(2 * mark) << "\"/>\n";
    }
  out << "</g>\n<g id=\"mobile-guards\">\n";
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].kind != GuardKind::kMobile) continue;
    const CellStrategy strategy(cells[i]);
    const GuardCell& c = strategy.cell();
    const std::string clip = "zone-clip-" + std::to_string(i);
    out << "<clipPath id=\"" << clip << "\"><polygon points=\"" << points_attr(f, c.ring) << "\"/></clipPath>\n";
    for (std::size_t j = 0; j < c.roadmap.spokes.size(); ++j) {
      const Spoke& s = c.roadmap.spokes[j];
      const Shadow& sh = strategy.shadows()[j];
      // The dynamic zone D_j: the points within r_j of the shadow ray l_j (clipped to the cell),
      // and the pocket beyond l_j, where the guard waits at the spoke's end.
      if (j < c.radii.size() && c.radii[j] > 0) {
        const PointD a = f.map(sh.corner), b = f.map(sh.end);
        out << "<line x1=\"" << fmt(a.x) << "\" y1=\"" << fmt(a.y) << "\" x2=\"" << fmt(b.x) << "\" y2=\""
            << fmt(b.y) << "\" stroke=\"#00acc1\" stroke-opacity=\"0.22\" stroke-linecap=\"round\" stroke-width=\""
            << fmt(2 * c.radii[j] * f.scale) << "\" clip-path=\"url(#" << clip << ")\"/>\n";
      }
      if (!sh.pocket.empty())
        draw_ring(out, f, sh.pocket, "fill=\"#7e57c2\" fill-opacity=\"0.22\" stroke=\"none\"");
      draw_segment(out, f, sh.corner, sh.end, "stroke=\"#00838f\" stroke-width=\"0.9\"");
      out << "<polyline points=\"" << points_attr(f, s.path.points)
          << "\" fill=\"none\" stroke=\"#e65100\" stroke-width=\"1.6\"/>\n";
      const PointD e = f.map(s.path.points.back());
      out << "<circle cx=\"" << fmt(e.x) << "\" cy=\"" << fmt(e.y) << "\" r=\"" << fmt(mark * 0.7)
          << "\" fill=\"#e65100\"/>\n";
    }
    const PointD h = f.map(c.roadmap.hub);
    out << "<polygon points=\"" << fmt(h.x) << "," << fmt(h.y - 1.6 * mark) << " " << fmt(h.x + 1.6 * mark) << ","
        << fmt(h.y) << " " << fmt(h.x) << "," << fmt(h.y + 1.6 * mark) << " " << fmt(h.x - 1.6 * mark) << ","
        << fmt(h.y) << "\" fill=\"#b71c1c\" stroke=\"white\" stroke-width=\"0.8\"/>\n";
  }
  out << "</g>\n<g id=\"verification\">\n";
  // Counterexamples: where the plan as first computed lost sight (re-planned pieces: hollow),
  // or where the final plan does (failed pieces: solid, with the line of sight).
  for (std::size_t k = 0; k < r.verification.size(); ++k) {
    const PieceVerification& pv = r.verification[k];
    const bool failed = pv.status == VerifyStatus::kFailed;
    const CellCheck* c = failed ? &pv.check : !pv.replan.empty() ? &pv.paper_check : nullptr;
    if (!c || !c->counterexample) continue;
    const PointD x = f.map(*c->counterexample);
    const std::string colour = failed ? "#d00000" : "#ff6f00";
    if (failed && c->counterexample_guard)
      draw_segment(out, f, *c->counterexample, *c->counterexample_guard,
                   "stroke=\"#d00000\" stroke-width=\"0.8\" stroke-dasharray=\"2,1\"");
    out << "<path d=\"M" << fmt(x.x - mark) << "," << fmt(x.y - mark) << " L" << fmt(x.x + mark) << ","
        << fmt(x.y + mark) << " M" << fmt(x.x - mark) << "," << fmt(x.y + mark) << " L" << fmt(x.x + mark) << ","
        << fmt(x.y - mark) << "\" stroke=\"" << colour << "\" stroke-width=\"" << (failed ? "2" : "1.2") << "\"/>\n";
  }
  for (const PiecePlan& plan : r.plans)
    for (const Diagonal& d : plan.replan_cuts)
      draw_segment(out, f, v[d.a], v[d.b], "stroke=\"#ff6f00\" stroke-width=\"1.4\" stroke-dasharray=\"2,2\"");
  out << "</g>\n<g id=\"piece-ids\" fill=\"#222\" text-anchor=\"middle\" dominant-baseline=\"central\">\n";
  for (std::size_t k = 0; k < r.partition.pieces.size(); ++k) {
    double cx = 0, cy = 0, xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    const auto& idx = r.partition.pieces[k].vertices;
    for (int i : idx) {
      const PointD d = f.map(v[i]);
      cx += d.x;
      cy += d.y;
      xmin = std::min(xmin, d.x);
      xmax = std::max(xmax, d.x);
      ymin = std::min(ymin, d.y);
      ymax = std::max(ymax, d.y);
    }
    cx /= idx.size();
    cy /= idx.size();
    const double size = std::clamp(std::min(xmax - xmin, ymax - ymin) / 2.5, 4.0, 14.0);
    out << "<text x=\"" << fmt(cx) << "\" y=\"" << fmt(cy) << "\" font-size=\"" << fmt(size)
        << "\">" << k << "</text>\n";
  }
  out << "</g>\n";

  // Legend, to the right of the drawing: what was drawn, and only that.
  SvgLegend legend;
  legend.title(file_name(r.path));
  int mobile_pieces = 0, split_pieces = 0;
  bool stars = false, kernels = false, reflex = false, replan_cuts = false, lost = false, lost_paper = false;
  for (std::size_t k = 0; k < r.plans.size(); ++k) {
    const PiecePlan& p = r.plans[k];
    mobile_pieces += p.plan == PlanKind::kMobile;
    split_pieces += p.plan == PlanKind::kSplit;
    stars |= !p.geometry.star_regions.empty();
    kernels |= !p.geometry.kernel.empty();
    for (const PiecePart& part : p.parts) kernels |= !part.geometry.kernel.empty();
    reflex |= !p.geometry.reflex.empty();
    replan_cuts |= !p.replan_cuts.empty();
    if (k < r.verification.size()) {
      const PieceVerification& pv = r.verification[k];
      lost |= pv.status == VerifyStatus::kFailed && pv.check.counterexample.has_value();
      lost_paper |= pv.status != VerifyStatus::kFailed && !pv.replan.empty() && pv.paper_check.counterexample;
    }
  }
  const bool any_mobile = std::any_of(cells.begin(), cells.end(), [](const GuardCell& g) { return g.kind == GuardKind::kMobile; });
  const bool any_static = std::any_of(cells.begin(), cells.end(), [](const GuardCell& g) { return g.kind == GuardKind::kStatic; });
  const bool merged = std::any_of(r.cells.begin(), r.cells.end(), [](const MergedCell& c) { return c.merged(); });
  // With holes n counts every ring's vertices and the art-gallery bound is floor((n+h)/3)
  // (Hoffmann, Kaufmann and Kriegel; Bjorling-Sachs and Souvaine); the stages' cut polygon has more.
  legend.fact(r.cut ? "n = " + std::to_string(r.cut->input_vertices()) + " in " + std::to_string(r.holes + 1) + " rings (" +
                          std::to_string(r.holes) + (r.holes == 1 ? " hole" : " holes") + ")"
                    : "n = " + std::to_string(n) + " vertices");
  legend.fact(std::to_string(r.plans.size()) + " pieces: " + std::to_string(mobile_pieces) + " mobile, " +
              std::to_string(split_pieces) + " split");
  legend.fact("guards = " + std::to_string(r.guards_total) +
              (r.cells.empty() ? std::string()
                               : " in " + std::to_string(r.cells.size()) + " cells (partition " +
                                     std::to_string(r.partition_guards_total) + ")"));
  legend.fact(r.cut ? "floor((n+h)/3) = " + std::to_string(r.holes_static_bound) + " static guards suffice"
                    : "floor(n/3) = " + std::to_string(r.chvatal_bound) + " static guards suffice");
  if (!r.quadrilaterals.empty())
    legend.fact(std::to_string(r.quadrilaterals.size()) + " quadrilaterals, floor(n/4) = " +
                std::to_string(r.orthogonal_bound));
  legend.fact("V_g*/V_e = " + fmt_ratio(r.speed_ratio) +
              (r.speed_ratio != r.paper_speed_ratio ? " (paper " + fmt_ratio(r.paper_speed_ratio) + ")" : "") +
              " (rounded up)");
  legend.fact(r.count(VerifyStatus::kSkipped) == static_cast<int>(r.plans.size())
                  ? std::string("not verified (--no-verify)")
                  : std::to_string(r.count(VerifyStatus::kProved)) + " proved (" + std::to_string(r.replanned()) +
                        " re-planned), " + std::to_string(r.count(VerifyStatus::kFailed)) + " failed, " +
                        std::to_string(r.count(VerifyStatus::kUnproved)) + " unproved");
  const auto entry = [&legend](const std::string& swatch, const std::string& label) { legend.entry(swatch, label); };
  entry("<rect x=\"0\" y=\"-5\" width=\"18\" height=\"12\" fill=\"" + piece_colour(1) +
            "\" fill-opacity=\"0.45\" stroke=\"#555\"/>",
        "piece (id at its centre)");
  if (mobile_pieces)
    entry("<rect x=\"0\" y=\"-5\" width=\"18\" height=\"12\" fill=\"" + piece_colour(2) +
              "\" fill-opacity=\"0.45\" stroke=\"#c00000\" stroke-width=\"1.6\" stroke-dasharray=\"5,2\"/>",
          "piece that needs a mobile guard");
  if (merged)
    entry("<rect x=\"0\" y=\"-5\" width=\"18\" height=\"12\" fill=\"none\" stroke=\"#111\" stroke-width=\"2.2\" "
          "stroke-opacity=\"0.8\"/>",
          "cell: pieces held by one guard");
  entry("<line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"black\" stroke-width=\"1.2\"/>", "wall");
  if (r.cut) {
    entry("<rect x=\"0\" y=\"-5\" width=\"18\" height=\"12\" fill=\"#9a9a9a\" stroke=\"black\"/>", "hole");
    entry("<line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"#0050c8\" stroke-width=\"1.4\" stroke-dasharray=\"2,2\"/>",
          "cut that opens a hole");
  }
  if (!r.quadrilaterals.empty())
    entry("<line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"#7a8bbf\" stroke-width=\"0.5\"/>",
          "quadrilateral side");
  if (!r.partition.cuts.empty())
    entry("<line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"#1f3fbf\" stroke-dasharray=\"4,3\"/>", "cut diagonal");
  if (split_pieces)
    entry("<line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"#8e24aa\" stroke-width=\"1.4\" "
          "stroke-dasharray=\"2,2\"/>",
          "9-gon split diagonal");
  if (stars)
    entry("<rect x=\"0\" y=\"-5\" width=\"18\" height=\"12\" fill=\"#ff9900\" fill-opacity=\"0.25\" "
          "stroke=\"#ff9900\"/>",
          "star region");
  if (kernels)
    entry("<rect x=\"0\" y=\"-5\" width=\"18\" height=\"12\" fill=\"#2e9e44\" fill-opacity=\"0.55\"/>", "kernel");
  if (reflex) entry("<circle cx=\"9\" cy=\"1\" r=\"3\" fill=\"#d01010\"/>", "reflex vertex (of its piece)");
  if (any_static) entry("<rect x=\"5\" y=\"-3\" width=\"8\" height=\"8\" fill=\"#0d47a1\"/>", "static guard");
  if (any_mobile) {
    entry("<polygon points=\"9,-5 15,1 9,7 3,1\" fill=\"#b71c1c\"/>", "mobile guard's hub");
    entry("<line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"#e65100\" stroke-width=\"1.6\"/>"
          "<circle cx=\"18\" cy=\"1\" r=\"2.5\" fill=\"#e65100\"/>",
          "spoke (geodesic legs) and its end");
    entry("<line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"#00acc1\" stroke-opacity=\"0.3\" stroke-width=\"10\" "
          "stroke-linecap=\"round\"/><line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"#00838f\"/>",
          "shadow ray l_j, zone D_j (r_j)");
    entry("<rect x=\"0\" y=\"-5\" width=\"18\" height=\"12\" fill=\"#7e57c2\" fill-opacity=\"0.3\"/>",
          "beyond l_j: guard at spoke end");
  }
  if (replan_cuts)
    entry("<line x1=\"0\" y1=\"1\" x2=\"18\" y2=\"1\" stroke=\"#ff6f00\" stroke-width=\"1.4\" "
          "stroke-dasharray=\"2,2\"/>",
          "cut by re-planning");
  if (lost_paper)
    entry("<path d=\"M4,-4 L14,6 M4,6 L14,-4\" stroke=\"#ff6f00\" stroke-width=\"1.2\"/>",
          "lost sight at the paper's speed");
  if (lost)
    entry("<path d=\"M4,-4 L14,6 M4,6 L14,-4\" stroke=\"#d00000\" stroke-width=\"2\"/>", "lost sight: plan failed");
  add_scale_bar(legend, r, f.scale);
  emit_svg(picture, "guardspeed: " + r.path, (maxx - minx) * f.scale, (maxy - miny) * f.scale, out.str(), legend);
}

}  // namespace guardspeed
