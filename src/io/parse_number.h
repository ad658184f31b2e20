#pragma once
/// @file parse_number.h
/// Exact parsing of coordinate tokens: rationals `p/q` and decimals `-12.5e3`.
#include <string>
#include <string_view>

#include "types.h"

namespace guardspeed {

/// Parses `p/q` or an integer `p` exactly. Throws Error("<where>: ...") on a malformed token,
/// a zero denominator or an over-long token.
Rational parse_rational(std::string_view token, const std::string& where);

/// Parses a decimal number (`12`, `-1.946`, `.5`, `3e-2`) as the exact decimal rational.
/// Rejects `nan`, `inf` and malformed tokens with Error("<where>: ...").
Rational parse_decimal(std::string_view token, const std::string& where);

/// Parses a decimal integer count (a vertex count), rejecting signs, fractions and huge values.
/// `what` names it in messages ("vertex count", "hole count").
long parse_count(std::string_view token, const std::string& where, const std::string& what = "vertex count");

}  // namespace guardspeed
