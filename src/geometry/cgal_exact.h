#pragma once
/// @file cgal_exact.h
/// Conversions between guardspeed::Rational (mpq_class) and CGAL Epeck numbers, whichever exact
/// rational type CGAL was configured with (mpq_class with gmpxx, Gmpq otherwise).
/// Include only in the CGAL translation units.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <type_traits>

#include "types.h"

namespace guardspeed::cgal {

using Epeck = CGAL::Epeck;
using ExactFT = std::decay_t<decltype(CGAL::exact(std::declval<Epeck::FT>()))>;

template <class E = ExactFT>
Epeck::FT to_ft(const Rational& r) {
  if constexpr (std::is_same_v<E, Rational>)
    return Epeck::FT(r);
  else
    return Epeck::FT(E(r.get_mpq_t()));
}

template <class E>
Rational from_exact(const E& e) {
  if constexpr (std::is_same_v<E, Rational>)
    return e;
  else
    return Rational(e.mpq());
}

inline Rational to_rational(const Epeck::FT& v) { return from_exact(CGAL::exact(v)); }

inline Epeck::Point_2 to_point(const Point& p) { return {to_ft(p.x), to_ft(p.y)}; }
inline Point to_exact(const Epeck::Point_2& p) { return {to_rational(p.x()), to_rational(p.y())}; }

}  // namespace guardspeed::cgal
