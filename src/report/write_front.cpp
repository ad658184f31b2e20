#include "report/write_front.h"
#include "report/svg_layout.h"
#include "report/xml_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace guardspeed {

/// The plan a point is, and the --plan that reproduces it with its cap: cells (the default),
/// static-cover (at cap 0, as solve delivers it), mixed (--plan fewest).
static std::string front_plan_name(const FrontPoint& p) {
  return p.mixed ? "mixed" : p.static_cover ? "static-cover" : "cells";
}

void write_front_csv(const std::vector<FrontPoint>& front, std::ostream& out) {
  // Every number round-trips (17 digits): a cap read back reproduces the point exactly.
  const std::streamsize precision = out.precision(17);
  out << "max_speed_ratio,guards,speed_ratio,mobile_guards,cells,proved,plan\n";
  for (const FrontPoint& p : front)
    out << p.cap << ',' << p.guards << ',' << p.speed_ratio << ',' << p.mobile << ',' << p.cells << ','
        << (p.proved ? "true" : "false") << ',' << front_plan_name(p) << '\n';
  out.precision(precision);
}

void write_front_json(const std::string& input, const std::vector<FrontPoint>& front, int partition_guards,
                      double partition_ratio, std::ostream& out) {
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const FrontPoint& p : front)
    points.push_back({{"max_speed_ratio", p.cap},
                      {"guards", p.guards},
                      {"speed_ratio", p.speed_ratio},
                      {"mobile_guards", p.mobile},
                      {"cells", p.cells},
                      {"proved", p.proved},
                      {"plan", front_plan_name(p)}});
  const nlohmann::ordered_json j = {{"schema", "guardspeed-front/1"},
                                    {"input", input},
                                    {"partition", {{"guards", partition_guards}, {"speed_ratio", partition_ratio}}},
                                    {"front", points}};
  out << j.dump(1) << '\n';
}

namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}
}  // namespace

std::string length17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

/// A round tick step (1, 2 or 5 times a power of ten) giving at most `most` steps over `span`.
double tick_step(double span, int most) {
  const double raw = span / most;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

void write_front_svg(const std::string& input, const std::vector<FrontPoint>& front, int partition_guards,
                     double partition_ratio, std::ostream& out) {
  int gmin = partition_guards, gmax = partition_guards;
  double vmax = partition_ratio;
  for (const FrontPoint& p : front) {
    gmin = std::min(gmin, p.guards), gmax = std::max(gmax, p.guards);
    vmax = std::max(vmax, p.speed_ratio);
  }
  if (gmax == gmin) ++gmax;
  if (!(vmax > 0)) vmax = 1;
  // Guards are whole: integer ticks, at most 8 of them, the axis widened to whole steps.
  const double gstep = std::max(1.0, tick_step(gmax - gmin, 8));
  const double g0 = std::floor(gmin / gstep) * gstep, g1 = std::ceil(gmax / gstep) * gstep;
  const double vstep = tick_step(1.05 * vmax, 5), v1 = std::ceil(1.05 * vmax / vstep) * vstep;
  const std::string title = "guards against proved V_g*/V_e";
  const std::string name = input.substr(input.find_last_of('/') + 1);
  const std::string key = "dots: the front (solve --max-speed-ratio reproduces each); square: the paper's partition";
  const double l = 70, r = 20, t = 58, b = 70;
  const double w = std::max({640.0, l + text_width(title, 14) + r, l + text_width(name, 12) + r, 16 + text_width(key, 12) + r});
  const double h = 420;
  const auto x = [&](double g) { return l + (g - g0) / (g1 - g0) * (w - l - r); };
  const auto y = [&](double v) { return h - b - v / v1 * (h - t - b); };
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(w) << "\" height=\"" << h << "\" viewBox=\"0 0 "
      << num(w) << " " << h << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
      << "fill=\"white\"/>\n";
  out << "<text x=\"" << l << "\" y=\"22\" font-size=\"14\">" << title << "</text>\n";
  out << "<text x=\"" << l << "\" y=\"40\">" << xml_escape(name) << "</text>\n";
  out << "<line x1=\"" << l << "\" y1=\"" << h - b << "\" x2=\"" << num(w - r) << "\" y2=\"" << h - b
      << "\" stroke=\"black\"/>\n<line x1=\"" << l << "\" y1=\"" << t << "\" x2=\"" << l << "\" y2=\"" << h - b
      << "\" stroke=\"black\"/>\n";
  out << "<text x=\"" << num((l + w - r) / 2) << "\" y=\"" << h - b + 36 << "\" text-anchor=\"middle\">guards</text>\n";
  out << "<text x=\"16\" y=\"" << (t + h - b) / 2 << "\" transform=\"rotate(-90 16 " << (t + h - b) / 2
      << ")\" text-anchor=\"middle\">V_g* / V_e (proved)</text>\n";
  for (double g = g0; g <= g1 + 0.5 * gstep; g += gstep)
    out << "<line x1=\"" << num(x(g)) << "\" y1=\"" << h - b << "\" x2=\"" << num(x(g)) << "\" y2=\"" << h - b + 4
        << "\" stroke=\"black\"/><text class=\"guard-tick\" x=\"" << num(x(g)) << "\" y=\"" << h - b + 17
        << "\" text-anchor=\"middle\">"
        << static_cast<long long>(std::llround(g)) << "</text>\n";
  for (int k = 0; k * vstep <= v1 + 0.5 * vstep; ++k) {
    const double v = k * vstep;
    out << "<line x1=\"" << l - 4 << "\" y1=\"" << num(y(v)) << "\" x2=\"" << l << "\" y2=\"" << num(y(v))
        << "\" stroke=\"black\"/><text x=\"" << l - 6 << "\" y=\"" << num(y(v) + 4) << "\" text-anchor=\"end\">"
        << length_text(v) << "</text>\n";
  }
  std::string path;
  for (std::size_t i = 0; i < front.size(); ++i) {
    path += (i ? " L" : "M") + num(x(front[i].guards)) + "," + num(y(front[i].speed_ratio));
    if (i + 1 < front.size()) path += " L" + num(x(front[i].guards)) + "," + num(y(front[i + 1].speed_ratio));
  }
  out << "<path d=\"" << path << "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"1.5\"/>\n";
  for (const FrontPoint& p : front)
    out << "<circle cx=\"" << num(x(p.guards)) << "\" cy=\"" << num(y(p.speed_ratio)) << "\" r=\"4\" fill=\"#1f5fbf\"><title>"
        << p.guards << " guards, V_g*/V_e " << format_up("%.6g", p.speed_ratio) << " (--max-speed-ratio "
        << length17(p.cap) << ")</title></circle>\n";
  out << "<rect x=\"" << num(x(partition_guards) - 4) << "\" y=\"" << num(y(partition_ratio) - 4)
      << "\" width=\"8\" height=\"8\" fill=\"#e08a00\"><title>the paper's partition: " << partition_guards
      << " guards</title></rect>\n";
  out << "<text x=\"16\" y=\"" << h - 10 << "\">" << key << "</text>\n";
  out << "</svg>\n";
}

}  // namespace guardspeed
