// Interesting Polygon Archive CSV: one contour per line, x0,y0,x1,y1,... with y down.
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

std::vector<Point> parse_csv(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!trim(line).empty()) lines.push_back(trim(line));
  if (lines.empty()) throw Error(where + ": empty file");
  if (lines.size() > 1) throw Error(holes_message(where));
  std::vector<std::string> fields;
  std::stringstream row(lines[0]);
  for (std::string f; std::getline(row, f, ',');) fields.push_back(trim(f));
  if (!lines[0].empty() && lines[0].back() == ',') fields.push_back("");
  if (fields.size() % 2 != 0)
    throw Error(where + ": wrong vertex count: " + std::to_string(fields.size()) +
                " values is not a whole number of x,y pairs");
  std::vector<Point> ring;
  for (std::size_t i = 0; i + 1 < fields.size(); i += 2) {
    const std::string at = where + ": vertex " + std::to_string(i / 2);
    // y points down in the archive: negate it to get a y-up frame.
    ring.push_back({parse_decimal(fields[i], at), -parse_decimal(fields[i + 1], at)});
  }
  return ring;
}

}  // namespace guardspeed
