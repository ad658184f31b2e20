#include "report/write_front.h"
#include "report/xml_text.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace guardspeed {

void write_front_csv(const std::vector<FrontPoint>& front, std::ostream& out) {
  // Every number round-trips (17 digits): a cap read back reproduces the point exactly.
  const std::streamsize precision = out.precision(17);
  out << "max_speed_ratio,guards,speed_ratio,mobile_guards,cells,proved\n";
  for (const FrontPoint& p : front)
    out << p.cap << ',' << p.guards << ',' << p.speed_ratio << ',' << p.mobile << ',' << p.cells << ','
        << (p.proved ? "true" : "false") << '\n';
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
                      {"proved", p.proved}});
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

void write_front_svg(const std::string& input, const std::vector<FrontPoint>& front, int partition_guards,
                     double partition_ratio, std::ostream& out) {
  const double w = 640, h = 400, l = 70, r = 20, t = 40, b = 50;
  int gmin = partition_guards, gmax = partition_guards;
  double vmax = partition_ratio;
  for (const FrontPoint& p : front) {
    gmin = std::min(gmin, p.guards), gmax = std::max(gmax, p.guards);
    vmax = std::max(vmax, p.speed_ratio);
  }
  if (gmax == gmin) ++gmax;
  if (!(vmax > 0)) vmax = 1;
  const auto x = [&](double g) { return l + (g - gmin) / (gmax - gmin) * (w - l - r); };
  const auto y = [&](double v) { return h - b - v / (1.05 * vmax) * (h - t - b); };
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<text x=\"" << l << "\" y=\"22\" font-size=\"14\">guards against proved V_g*/V_e: " << xml_escape(input)
      << "</text>\n";
  out << "<line x1=\"" << l << "\" y1=\"" << h - b << "\" x2=\"" << w - r << "\" y2=\"" << h - b
      << "\" stroke=\"black\"/>\n<line x1=\"" << l << "\" y1=\"" << t << "\" x2=\"" << l << "\" y2=\"" << h - b
      << "\" stroke=\"black\"/>\n";
  out << "<text x=\"" << (l + w - r) / 2 << "\" y=\"" << h - 12 << "\" text-anchor=\"middle\">guards</text>\n";
  out << "<text x=\"16\" y=\"" << (t + h - b) / 2 << "\" transform=\"rotate(-90 16 " << (t + h - b) / 2
      << ")\" text-anchor=\"middle\">V_g* / V_e (proved)</text>\n";
  for (int k = 0; k <= 4; ++k) {
    const double g = gmin + (gmax - gmin) * k / 4.0, v = 1.05 * vmax * k / 4.0;
    out << "<text x=\"" << num(x(g)) << "\" y=\"" << h - b + 16 << "\" text-anchor=\"middle\">" << num(g)
        << "</text>\n<text x=\"" << l - 6 << "\" y=\"" << num(y(v) + 4) << "\" text-anchor=\"end\">" << num(v)
        << "</text>\n";
  }
  std::string path;
  for (std::size_t i = 0; i < front.size(); ++i) {
    path += (i ? " L" : "M") + num(x(front[i].guards)) + "," + num(y(front[i].speed_ratio));
    if (i + 1 < front.size()) path += " L" + num(x(front[i].guards)) + "," + num(y(front[i + 1].speed_ratio));
  }
  out << "<path d=\"" << path << "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"1.5\"/>\n";
  for (const FrontPoint& p : front)
    out << "<circle cx=\"" << num(x(p.guards)) << "\" cy=\"" << num(y(p.speed_ratio))
        << "\" r=\"4\" fill=\"#1f5fbf\"><title>" << p.guards << " guards, V_g*/V_e " << p.speed_ratio
        << " (--max-speed-ratio " << p.cap << ")</title></circle>\n";
  out << "<rect x=\"" << num(x(partition_guards) - 4) << "\" y=\"" << num(y(partition_ratio) - 4)
      << "\" width=\"8\" height=\"8\" fill=\"#e08a00\"><title>the paper's partition: " << partition_guards
      << " guards</title></rect>\n";
  out << "<text x=\"" << w - r - 220 << "\" y=\"" << t + 10 << "\" fill=\"#e08a00\">square: the paper's partition</text>\n";
  out << "</svg>\n";
}

}  // namespace guardspeed
