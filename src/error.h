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

}  // namespace guardspeed
