// AGPLIB .pol and CGAL .poly: a vertex count followed by 2n coordinates.
#include <cctype>
#include <string_view>

#include "error.h"
#include "io/parse_number.h"
#include "io/readers.h"

namespace guardspeed {

std::string holes_message(const std::string& where) {
  return where + ": polygon has holes; guardspeed handles simply-connected floor plans";
}

namespace {

using CoordinateParser = Rational (*)(std::string_view, const std::string&);

std::vector<Point> parse_counted(const std::string& text, const std::string& where,
                                 CoordinateParser parse) {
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
  const std::size_t available = tokens.size() - 1;
  if (available < static_cast<std::size_t>(2 * n))
    throw Error(where + ": wrong vertex count: header says " + std::to_string(n) +
                " vertices but " + std::to_string(available) + " coordinates follow (need " +
                std::to_string(2 * n) + ")");
  std::vector<Point> ring;
  ring.reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    const std::string at = where + ": vertex " + std::to_string(i);
    ring.push_back({parse(tokens[1 + 2 * i], at), parse(tokens[2 + 2 * i], at)});
  }
  const std::size_t rest = 1 + 2 * static_cast<std::size_t>(n);
  if (rest < tokens.size()) {
    // AGPLIB continues with a hole count; 0 holes is a simple polygon.
    long holes = -1;
    try {
      holes = parse_count(tokens[rest], where);
    } catch (const Error&) {
    }
    if (holes == 0 && rest + 1 == tokens.size()) return ring;
    if (holes > 0) throw Error(holes_message(where));
    throw Error(where + ": wrong vertex count: header says " + std::to_string(n) +
                " vertices but " + std::to_string(available) + " coordinates follow");
  }
  return ring;
}

}  // namespace

std::vector<Point> parse_pol(const std::string& text, const std::string& where) {
  return parse_counted(text, where, &parse_rational);
}

std::vector<Point> parse_cgal_poly(const std::string& text, const std::string& where) {
  return parse_counted(text, where, &parse_decimal);
}

}  // namespace guardspeed
