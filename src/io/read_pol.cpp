// AGPLIB .pol and CGAL .poly: a vertex count followed by 2n coordinates.
#include <cctype>
#include <string_view>

#include <algorithm>

#include "error.h"
#include "io/parse_number.h"
#include "io/read_polygon.h"
#include "io/readers.h"

namespace guardspeed {

std::string holes_message(const std::string& where) {
  return where + ": polygon has holes; guardspeed handles simply-connected floor plans";
}

namespace {

using CoordinateParser = Rational (*)(std::string_view, const std::string&);

std::vector<Point> parse_counted(const std::string& text, const std::string& where,
                                 CoordinateParser parse, Rings* holes_out) {
  std::vector<std::string_view> tokens;
  const std::size_t size = text.size();
  for (std::size_t i = 0; i < size;) {
    while (i < size && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const std::size_t b = i;
    while (i < size && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i > b) tokens.emplace_back(text.data() + b, i - b);
  }
  if (tokens.empty()) throw Error(where + ": empty file");
  const long n = parse_count(tokens[0], where);
  // Refused before a single coordinate is parsed (exact parsing of 10^6 of them takes seconds).
  if (n > static_cast<long>(kMaxInputVertices))
    throw Error(where + ": " + std::to_string(n) + " vertices; at most " + std::to_string(kMaxInputVertices) +
                " are planned");
  const std::size_t available = tokens.size() - 1;
  if (available < static_cast<std::size_t>(2 * n))
    throw Error(where + ": wrong vertex count: header says " + std::to_string(n) +
                " vertices but " + std::to_string(available) + " coordinates follow (need " +
                std::to_string(2 * n) + ")");
  std::size_t next = 1;
  const auto read_ring = [&](long count, const std::string& label) {
    std::vector<Point> ring;
    ring.reserve(static_cast<std::size_t>(count));
    for (long i = 0; i < count; ++i) {
      const std::string at = where + ": " + label + "vertex " + std::to_string(i);
      ring.push_back({parse(tokens[next], at), parse(tokens[next + 1], at)});
      next += 2;
    }
    return ring;
  };
  std::vector<Point> ring = read_ring(n, "");
  if (next == tokens.size()) return ring;
  // AGPLIB continues with a hole count (POL-H); 0 holes is a simple polygon.
  long holes = -1;
  const std::string_view count = tokens[next];
  if (!count.empty() && std::all_of(count.begin(), count.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
    holes = parse_count(count, where, "hole count");  // a count too large is named as the hole count
  if (holes < 0)
    throw Error(where + ": wrong vertex count: header says " + std::to_string(n) +
                " vertices but " + std::to_string(available) + " coordinates follow");
  ++next;
  if (holes > 0 && !holes_out) throw Error(holes_message(where));
  if (holes > static_cast<long>((tokens.size() - next) / 7))
    throw Error(where + ": hole count " + std::to_string(holes) + " is more than the " +
                std::to_string(tokens.size() - next) + " remaining values can hold");
  for (long k = 0; k < holes; ++k) {
    const std::string label = "hole " + std::to_string(k + 1);
    if (next >= tokens.size()) throw Error(where + ": " + label + ": missing vertex count");
    const long m = parse_count(tokens[next], where + ": " + label);
    if (m > static_cast<long>(kMaxInputVertices))
      throw Error(where + ": " + label + ": " + std::to_string(m) + " vertices; at most " +
                  std::to_string(kMaxInputVertices) + " are planned");
    ++next;
    if (tokens.size() - next < static_cast<std::size_t>(2 * m))
      throw Error(where + ": " + label + ": wrong vertex count: says " + std::to_string(m) + " vertices but " +
                  std::to_string(tokens.size() - next) + " values follow (need " + std::to_string(2 * m) + ")");
    holes_out->push_back(read_ring(m, label + " "));
  }
  if (next != tokens.size())
    throw Error(where + ": " + std::to_string(tokens.size() - next) + " unexpected values after the last ring");
  return ring;
}

}  // namespace

std::vector<Point> parse_pol(const std::string& text, const std::string& where, Rings* holes) {
  return parse_counted(text, where, &parse_rational, holes);
}

std::vector<Point> parse_cgal_poly(const std::string& text, const std::string& where, Rings* holes) {
  return parse_counted(text, where, &parse_decimal, holes);
}

}  // namespace guardspeed
