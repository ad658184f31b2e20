#include "report/write_animation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "geometry/exact_geometry.h"
#include "report/svg_layout.h"

namespace guardspeed {

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

struct View {
  double minx, maxy, scale, margin = 20;
  PointD map(const PointD& d) const { return {margin + (d.x - minx) * scale, margin + (maxy - d.y) * scale}; }
};

std::string points_attr(const View& v, const std::vector<Point>& ring) {
  std::string s;
  for (const Point& p : ring) {
    const PointD d = v.map(to_double(p));
    s += fmt(d.x) + "," + fmt(d.y) + " ";
  }
  return s;
}

/// <animate> of one attribute through the frames' values.
std::string animate(const std::string& attr, const std::vector<std::string>& values, double seconds,
                    bool discrete = false) {
  std::string v;
  for (const std::string& s : values) v += s + ";";
  if (!v.empty()) v.pop_back();
  return "<animate attributeName=\"" + attr + "\" values=\"" + v + "\" dur=\"" + fmt(seconds) +
         "s\" repeatCount=\"indefinite\"" + (discrete ? " calcMode=\"discrete\"" : "") + "/>";
}

}  // namespace

void write_animation(const PolygonStrategy& strategy, const SimulationResult& run, std::ostream& out) {
  const BoxD box = bounding_box(strategy.polygon());
  const double w = box.x1 - box.x0, h = box.y1 - box.y0;
  View view{box.x0, box.y1, 800 / std::max(w, h)};
  // The caption, two lines under the plan; the picture is wide enough for both.
  char share[160];
  std::snprintf(share, sizeof share, "intruder: orange seen by its piece's guard (%.1f%% of %d steps),",
                run.steps ? 100.0 * run.steps_own_guard / run.steps : 100.0, run.steps);
  char rest[160];
  std::snprintf(rest, sizeof rest, "yellow only by another, red lost (%.1f%%); guards: mobile blue, static green",
                100 * (1 - run.share_in_sight()));
  const std::string caption[] = {share, rest};
  constexpr double kFont = 13;
  double text = 0;
  for (const std::string& line : caption) text = std::max(text, text_width(line, kFont));
  const double width = std::max(w * view.scale, text) + 2 * view.margin;
  const double height = h * view.scale + 2 * view.margin + 2 * 18 + 8;
  const double seconds = std::max(4.0, std::min(60.0, run.frames.size() / 24.0));
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width) << "\" height=\"" << fmt(height)
      << "\" viewBox=\"0 0 " << fmt(width) << " " << fmt(height) << "\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<polygon points=\"" << points_attr(view, strategy.outer()) << "\" fill=\"#f4f4f4\" stroke=\"#222\" stroke-width=\"1.5\"/>\n";
  for (const auto& hole : strategy.holes())
    out << "<polygon points=\"" << points_attr(view, hole) << "\" fill=\"#9a9a9a\" stroke=\"#222\" stroke-width=\"1.5\"/>\n";
  for (int i = 0; i < strategy.size(); ++i) {
    if (strategy.held(i)) continue;  // a static cover's part: its guards are drawn below
    const GuardCell& c = strategy.cell(i).cell();
    out << "<polygon points=\"" << points_attr(view, c.ring) << "\" fill=\"none\" stroke=\"#999\" stroke-width=\"0.5\"/>\n";
    if (c.kind != GuardKind::kMobile) continue;
    for (const Spoke& s : c.roadmap.spokes)
      out << "<polyline points=\"" << points_attr(view, s.path.points)
          << "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"1.5\" stroke-dasharray=\"4 2\"/>\n";
  }
  // Guards: a static cover's, then each cell's (but those the cover holds).
  for (const Point& c : strategy.cover_guards()) {
    const PointD p = view.map(to_double(c));
    out << "<circle r=\"3.5\" fill=\"#2a8a2a\" cx=\"" << fmt(p.x) << "\" cy=\"" << fmt(p.y) << "\"/>\n";
  }
  for (int i = 0; i < strategy.size(); ++i) {
    if (strategy.held(i)) continue;
    std::vector<std::string> xs, ys;
    for (const Frame& f : run.frames) {
      const PointD p = view.map(f.guards[i]);
      xs.push_back(fmt(p.x));
      ys.push_back(fmt(p.y));
    }
    const bool mobile = strategy.cell(i).cell().kind == GuardKind::kMobile;
    out << "<circle r=\"" << (mobile ? 5 : 3.5) << "\" fill=\"" << (mobile ? "#1f5fbf" : "#2a8a2a") << "\" cx=\""
        << xs.front() << "\" cy=\"" << ys.front() << "\">";
    if (mobile) out << animate("cx", xs, seconds) << animate("cy", ys, seconds);
    out << "</circle>\n";
  }
  // The intruder, red while out of sight.
  std::vector<std::string> xs, ys, fill, label;
  for (const Frame& f : run.frames) {
    const PointD p = view.map(f.intruder);
    xs.push_back(fmt(p.x));
    ys.push_back(fmt(p.y));
    fill.push_back(f.own_guard ? "#e08a00" : f.in_sight ? "#ffd54f" : "#d00000");
  }
  out << "<circle r=\"5\" stroke=\"black\" stroke-width=\"1\" cx=\"" << xs.front() << "\" cy=\"" << ys.front()
      << "\" fill=\"" << fill.front() << "\">" << animate("cx", xs, seconds) << animate("cy", ys, seconds)
      << animate("fill", fill, seconds, true) << "</circle>\n";
  for (int k = 0; k < 2; ++k)
    out << "<text x=\"" << fmt(view.margin) << "\" y=\"" << fmt(height - 12 - 18 * (1 - k))
        << "\" font-family=\"sans-serif\" font-size=\"" << kFont << "\">" << xml_escape(caption[k]) << "</text>\n";
  out << "</svg>\n";
}

}  // namespace guardspeed
