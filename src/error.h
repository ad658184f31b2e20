#pragma once
/// @file error.h
/// The one exception type of guardspeed: bad input or misuse, said in one line.
#include <stdexcept>
#include <string>

namespace guardspeed {

/// Thrown for bad input or misuse. The message names what went wrong and where,
/// in one line, e.g. `rooms.pol: vertex 12 duplicates vertex 7`.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// A message made safe to print as one line: control characters (a newline in quoted input, an
/// escape sequence) become \xNN, and anything past `limit` bytes is cut with "...".
inline std::string one_line(const std::string& message, std::size_t limit = 600) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (const char ch : message) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (out.size() >= limit) {
      out += "...";
      break;
    }
    if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

}  // namespace guardspeed
