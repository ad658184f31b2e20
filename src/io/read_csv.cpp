// CSV in two layouts: the Interesting Polygon Archive's (one contour per line, x0,y0,x1,y1,... with
// y down) and one vertex per row (x,y with y up, an optional header, blank rows between rings).
#include <algorithm>
#include <cctype>
#include <sstream>

#include "error.h"
#include "io/parse_number.h"
#include "io/readers.h"

namespace guardspeed {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}
}  // namespace

/// One vertex per row, `x,y` (y up), an optional header row, rings separated by blank rows (the
/// first the outer wall, the others holes).
std::vector<Point> parse_csv_rows(const std::string& text, const std::string& where, Rings* holes) {
  std::istringstream in(text);
  std::vector<std::vector<Point>> rings(1);
  std::size_t row = 0;
  bool header_seen = false;
  for (std::string line; std::getline(in, line);) {
    ++row;
    const std::string t = trim(line);
    if (t.empty()) {
      if (!rings.back().empty()) rings.emplace_back();
      continue;
    }
    const std::size_t comma = t.find(',');
    const std::string x = trim(t.substr(0, comma)), y = trim(t.substr(comma + 1));
    const bool numeric = !x.empty() && (std::isdigit(static_cast<unsigned char>(x[0])) || x[0] == '-' || x[0] == '+' || x[0] == '.');
    if (!numeric && !header_seen && rings.size() == 1 && rings[0].empty()) {
      header_seen = true;  // a header row such as "x,y"
      continue;
    }
    const std::string at = where + ": row " + std::to_string(row);
    rings.back().push_back({parse_decimal(x, at), parse_decimal(y, at)});
  }
  if (rings.back().empty()) rings.pop_back();
  if (rings.empty()) throw Error(where + ": no vertex rows");
  if (rings.size() > 1 && !holes) throw Error(holes_message(where));
  for (std::size_t r = 1; r < rings.size(); ++r) holes->push_back(std::move(rings[r]));
  return std::move(rings[0]);
}

std::vector<Point> parse_csv(const std::string& text, const std::string& where, Rings* holes) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!trim(line).empty()) lines.push_back(trim(line));
  if (lines.empty()) throw Error(where + ": empty file");
  const auto fields_of = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
  // Every row one x,y pair (a header row allowed): a vertex per row. A contour per line has at
  // least 3 pairs, so the two layouts never meet.
  if (lines.size() >= 3 && std::all_of(lines.begin(), lines.end(), [&](const std::string& l) { return fields_of(l) == 2; }))
    return parse_csv_rows(text, where, holes);
  if (lines.size() > 1 && !holes) throw Error(holes_message(where));
  std::vector<Point> outer;
  for (std::size_t r = 0; r < lines.size(); ++r) {
    const std::string label = r == 0 ? "" : "hole " + std::to_string(r) + " ";
    std::vector<std::string> fields;
    std::stringstream row(lines[r]);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(trim(f));
    if (!lines[r].empty() && lines[r].back() == ',') fields.push_back("");
    if (fields.size() % 2 != 0)
      throw Error(where + ": " + label + "wrong vertex count: " + std::to_string(fields.size()) +
                  " values is not a whole number of x,y pairs");
    std::vector<Point> ring;
    for (std::size_t i = 0; i + 1 < fields.size(); i += 2) {
      const std::string at = where + ": " + label + "vertex " + std::to_string(i / 2);
      // y points down in the archive: negate it to get a y-up frame.
      ring.push_back({parse_decimal(fields[i], at), -parse_decimal(fields[i + 1], at)});
    }
    if (r == 0) outer = std::move(ring);
    else holes->push_back(std::move(ring));
  }
  return outer;
}

}  // namespace guardspeed
