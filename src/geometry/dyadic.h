#pragma once
/// @file dyadic.h
/// Exact means of rationals whose denominators are powers of two (every coordinate read from a
/// file of doubles, and the prover's midpoints of them), done on integers: GMP's rational
/// arithmetic finds a gcd at every step to keep its canonical form, which these do not need.
/// Each gives the same canonical rational as GMP's own operations, and uses them where an
/// argument is not of this kind. (A point at a double fraction along a spoke is not: spokes
/// start at the hub, a general rational, and GMP's own product is faster there.)
#include "types.h"

namespace guardspeed {

/// out = (a + b) / 2.
void midpoint(Rational& out, const Rational& a, const Rational& b);
/// out = (a + b + c) / 3.
void mean3(Rational& out, const Rational& a, const Rational& b, const Rational& c);

}  // namespace guardspeed
