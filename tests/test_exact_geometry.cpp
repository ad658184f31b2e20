// The filtered predicates (FilteredRing, segment_in_polygon's floating-point fast path) against a
// plain exact reference written here, on real pieces and on the degenerate points that break
// filters: vertices, points on edges, points on edges' extensions, points on lines through two
// vertices, near-misses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

#include "geometry/dyadic.h"
#include "geometry/exact_geometry.h"
#include "pipeline.h"
#include "test_support.h"

namespace guardspeed {
namespace {

using test::reference_locate;
using test::reference_segment_inside;

/// Test points for a ring: vertices, edge points (exact fractions), points on edge extensions,
/// and seeded random points in and around its box.
std::vector<Point> probe_points(const std::vector<Point>& ring, std::mt19937& rng) {
  std::vector<Point> out(ring.begin(), ring.end());
  const std::size_t m = ring.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Point &a = ring[i], &b = ring[(i + 1) % m];
    for (const Rational& t : {Rational(1, 2), Rational(1, 3), Rational(-1, 2), Rational(3, 2)})
      out.push_back(Point{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
  }
  // Points beyond a vertex on the line from another one, and just short of it: segments from the
  // first vertex pass exactly through the second (the contacts the predicates settle alone).
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t step : {2, 3}) {
      const Point &a = ring[i], &c = ring[(i + step) % m];
      for (const Rational& t : {Rational(2), Rational(5, 4), Rational(-1)})
        out.push_back(Point{a.x + t * (c.x - a.x), a.y + t * (c.y - a.y)});
    }
  const BoxD box = bounding_box(ring);
  std::uniform_real_distribution<double> ux(box.x0 - 0.1 * (box.x1 - box.x0), box.x1 + 0.1 * (box.x1 - box.x0));
  std::uniform_real_distribution<double> uy(box.y0 - 0.1 * (box.y1 - box.y0), box.y1 + 0.1 * (box.y1 - box.y0));
  for (int k = 0; k < 12; ++k) out.push_back(Point{Rational(ux(rng)), Rational(uy(rng))});
  return out;
}

TEST(ExactGeometry, OrientationMatchesThePlainExactReference) {
  // Wide rationals (AGPLIB-like), negative ones, integers; collinear triples built exactly, and
  // near-collinear ones one part in 2^80 off the line, which no floating-point filter decides.
  std::mt19937_64 rng(7);
  auto wide = [&](bool negative) {
    Rational v(mpz_class(static_cast<unsigned long>(rng() >> 1)) * mpz_class(static_cast<unsigned long>(rng() >> 1)),
               mpz_class(static_cast<unsigned long>(rng() >> 1) | 1));
    v.canonicalize();
    return negative && (rng() & 1) ? Rational(-v) : v;
  };
  int zeros = 0, checked = 0;
  for (int k = 0; k < 3000; ++k) {
    const bool neg = k % 2;
    const Point a{wide(neg), wide(neg)}, b{wide(neg), wide(neg)};
    const Rational t = wide(false) / wide(false);
    Point c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    if (k % 3 == 1) c.y += Rational(1, mpz_class(1) << 80) * (b.x - a.x);  // just off the line
    if (k % 3 == 2) c = Point{wide(neg), wide(neg)};
    for (const auto& [p, q, r] : {std::tuple{a, b, c}, std::tuple{b, c, a}, std::tuple{c, b, a}}) {
      const int want = test::reference_orientation(p, q, r);
      ASSERT_EQ(orientation(p, q, r), want) << k;
      zeros += want == 0;
      ++checked;
    }
  }
  EXPECT_GT(zeros, checked / 4);  // the exact path is exercised, on both answers
  EXPECT_LT(zeros, checked / 2);
}

TEST(ExactGeometry, DotSignAndSegmentDistancesMatchThePlainExactReference) {
  // The dot-product filter never contradicts the exact sign, and the nearest point of a segment
  // and the squared distance to it (built without the foot) equal a plain reference: clamp
  // t = (x - a).(b - a) / |b - a|^2 to [0, 1]. Points at the ends' perpendiculars exactly (dot 0),
  // just beyond them, inside and outside, on wide rationals.
  std::mt19937_64 rng(11);
  auto wide = [&] {
    Rational v(mpz_class(static_cast<unsigned long>(rng() >> 1)) * mpz_class(static_cast<unsigned long>(rng() >> 1)),
               mpz_class(static_cast<unsigned long>(rng() >> 1) | 1));
    v.canonicalize();
    return rng() & 1 ? Rational(-v) : v;
  };
  int undecided = 0, clamped = 0, inside = 0;
  for (int k = 0; k < 2000; ++k) {
    const Point a{wide(), wide()}, b{wide(), wide()};
    const Rational dx = b.x - a.x, dy = b.y - a.y;
    Rational t = k % 4 == 0   ? Rational(0)
                 : k % 4 == 1 ? Rational(1)
                 : k % 4 == 2 ? Rational(static_cast<long>(rng() % 1000) + 1, 1002)  // inside
                              : wide() / wide();
    t.canonicalize();
    const Rational off = k % 8 < 4 ? wide() / wide() : Rational(1, mpz_class(1) << 70);
    // x = a + t (b - a) + off * (b - a) rotated: its foot parameter is exactly t.
    const Point x{a.x + t * dx - off * dy, a.y + t * dy + off * dx};
    const Rational dot = (x.x - a.x) * dx + (x.y - a.y) * dy, len2 = dx * dx + dy * dy;
    const int want = sgn(dot);
    const int got = dot_sign_filter(to_double(a), to_double(b), to_double(x));
    ASSERT_TRUE(got == 2 || got == want) << k;
    undecided += got == 2;
    Rational u = dot / len2;
    if (u < 0) u = 0;
    if (u > 1) u = 1;
    const Point foot{a.x + u * dx, a.y + u * dy};
    (u == 0 || u == 1 ? clamped : inside) += 1;
    ASSERT_EQ(nearest_on_segment(a, b, x), foot) << k;
    const Rational ex = x.x - foot.x, ey = x.y - foot.y;
    ASSERT_EQ(squared_distance_to_segment(a, b, x), Rational(ex * ex + ey * ey)) << k;
  }
  EXPECT_GT(undecided, 100);  // the exact ties reach the exact path
  EXPECT_GT(clamped, 500);
  EXPECT_GT(inside, 450);
}

TEST(ExactGeometry, FilteredPredicatesMatchThePlainExactReference) {
  std::mt19937 rng(99);
  int rings = 0, located = 0, segments = 0, inside = 0;
  for (const char* file : {"agplib/randsimple-200-1.pol", "office_like/simple_200_1.graphml.xz",
                           "agplib/vonkoch-100-1.pol", "ipa_csv/skimage-horse.csv"}) {
    const Report r = solve_file(test::data_path(file), test::paper_plan());
    for (std::size_t k = 0; k < r.partition.pieces.size(); ++k) {
      const std::vector<Point> ring = test::ring_of(r.polygon, r.partition.pieces[k].vertices);
      const FilteredRing fr(ring);
      // The same ring clockwise: the contact tests work in the ring's own orientation.
      const std::vector<Point> cw(ring.rbegin(), ring.rend());
      const FilteredRing fr_cw(cw);
      ++rings;
      const std::vector<Point> probes = probe_points(ring, rng);
      for (const Point& p : probes) {
        const int want = reference_locate(ring, p);
        ASSERT_EQ(locate_in_polygon(ring, p), want) << file << " piece " << k;
        ASSERT_EQ(fr.locate(p), want) << file << " piece " << k;
        ++located;
      }
      for (std::size_t i = 0; i < probes.size(); ++i)
        for (std::size_t j = i + 1; j < probes.size(); j += 2) {
          const bool want = reference_segment_inside(ring, probes[i], probes[j]);
          ASSERT_EQ(segment_in_polygon(ring, probes[i], probes[j]), want) << file << " piece " << k << " " << i << "-" << j;
          ASSERT_EQ(fr.contains_segment(probes[i], to_double(probes[i]), probes[j], to_double(probes[j])), want)
              << file << " piece " << k << " " << i << "-" << j;
          ASSERT_EQ(fr_cw.contains_segment(probes[j], to_double(probes[j]), probes[i], to_double(probes[i])), want)
              << file << " piece " << k << " " << i << "-" << j << " (clockwise)";
          ASSERT_EQ(segment_in_polygon(cw, probes[i], probes[j]), want) << file << " piece " << k << " (clockwise)";
          ++segments;
          inside += want;
        }
    }
  }
  EXPECT_GT(rings, 100);
  EXPECT_GT(located, 2000);
  EXPECT_GT(segments, 20000);
  EXPECT_GT(inside, segments / 20);       // both outcomes are well represented
  EXPECT_LT(inside, segments - segments / 20);
}


// to_double's shortcut for power-of-two denominators gives GMP's own truncated double: on dyadic
// values of every size and sign (a double's own value, halves of sums, numerators past 1000 bits,
// values near the ends of the normal range) and on others (thirds), where it defers to GMP.
TEST(ExactGeometry, ToDoubleIsGmpsTruncatedDouble) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> e(-1070, 1023);  // finite doubles, subnormal ones included
  int dyadic = 0;
  for (int k = 0; k < 20000; ++k) {
    Rational q(std::ldexp(u(rng), e(rng)));
    switch (k % 5) {
      case 1: q = (q + Rational(std::ldexp(u(rng), e(rng)))) / 2; break;                 // a midpoint
      case 2: q = q * Rational(std::ldexp(u(rng), e(rng))) + Rational(u(rng)); break;    // long numerator
      case 3: q = q / 3; break;                                                          // not dyadic
      case 4: mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<unsigned long>(k % 2048)); break;
      default: break;
    }
    const mpz_srcptr den = mpq_denref(q.get_mpq_t());
    dyadic += mpz_scan1(den, 0) == mpz_sizeinbase(den, 2) - 1;
    const double fast = to_double(q), gmp = q.get_d();
    ASSERT_TRUE(fast == gmp || (std::isnan(fast) && std::isnan(gmp))) << q.get_str() << ": " << fast << " against " << gmp;
  }
  EXPECT_GT(dyadic, 10000);  // the shortcut was taken
  for (const Rational& q : {Rational(0), Rational(-1, 1024), Rational(1, 3), Rational(-7, 2)})
    EXPECT_EQ(to_double(q), q.get_d());
}

// PathLengthBounds (a spoke's exact length kept for many radii) answers as least_ratio_bound does
// from scratch, and its answer q is the least double with q * r at least the exact length: a
// reference with the square roots bounded to 300 bits here says q * r covers the length and the
// double below does not, where the reference can tell.
TEST(ExactGeometry, PathLengthBoundsAnswerTheLeastRatioBound) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1e6, 1e6), r(1e-3, 1e4);
  const auto root = [](const Rational& v, bool up) {  // sqrt(v) bounded to 2^-300
    mpz_class n = v.get_num(), d = v.get_den(), s;
    mpz_mul_2exp(n.get_mpz_t(), n.get_mpz_t(), 600);
    mpz_tdiv_q(s.get_mpz_t(), n.get_mpz_t(), d.get_mpz_t());
    mpz_sqrt(s.get_mpz_t(), s.get_mpz_t());
    if (up) s += 1;
    Rational q(s);
    mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), 300);
    return q;
  };
  for (int k = 0; k < 300; ++k) {
    std::vector<Point> path;
    const int legs = 1 + k % 4;
    for (int i = 0; i <= legs; ++i) path.push_back(Point{Rational(u(rng)), Rational(u(rng))});
    const PathLengthBounds bounds(path);
    EXPECT_EQ(bounds.upper(), path_length_up(path));
    for (int t = 0; t < 4; ++t) {
      const double radius = r(rng);
      const double q = bounds.least_ratio_bound(radius);
      ASSERT_EQ(q, least_ratio_bound(path, radius));
      Rational lo = 0, hi = 0;
      for (int i = 1; i <= legs; ++i) {
        const Rational dx = path[i].x - path[i - 1].x, dy = path[i].y - path[i - 1].y;
        lo += root(dx * dx + dy * dy, false);
        hi += root(dx * dx + dy * dy, true);
      }
      EXPECT_GE(Rational(q) * Rational(radius), lo) << "the bound is below the length";
      const Rational below = Rational(std::nextafter(q, 0.0)) * Rational(radius);
      if (below > hi) ADD_FAILURE() << "a smaller double is also a bound";
    }
  }
}


// The dyadic shortcuts (midpoint, mean3) give GMP's own canonical rationals: on
// dyadic values (doubles, their halves, huge and tiny exponents, zero, opposite signs that cancel)
// and on others (thirds), where they defer to GMP.
TEST(ExactGeometry, DyadicArithmeticIsGmpsArithmetic) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> e(-1070, 1023);
  const auto value = [&](int k) {
    Rational q(std::ldexp(u(rng), e(rng)));
    if (k % 7 == 3) q /= 3;
    if (k % 11 == 5) q = 0;
    if (k % 13 == 7) mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), 1500);
    return q;
  };
  for (int k = 0; k < 20000; ++k) {
    const Rational a = value(k), b = (k % 17 == 0) ? Rational(-a) : value(k + 1), c = value(k + 2);
    Rational m, g;
    midpoint(m, a, b);
    EXPECT_EQ(m, Rational((a + b) / 2));
    mean3(m, a, b, c);
    g = (a + b + c) / 3;
    ASSERT_EQ(m, g);
    ASSERT_EQ(mpz_cmp(mpq_denref(m.get_mpq_t()), mpq_denref(g.get_mpq_t())), 0) << "not canonical";
    ASSERT_EQ(mpz_cmp(mpq_numref(m.get_mpq_t()), mpq_numref(g.get_mpq_t())), 0) << "not canonical";
    midpoint(m, a, c);
    g = (a + c) / 2;
    ASSERT_EQ(mpz_cmp(mpq_numref(m.get_mpq_t()), mpq_numref(g.get_mpq_t())), 0) << "not canonical";
    ASSERT_EQ(mpz_cmp(mpq_denref(m.get_mpq_t()), mpq_denref(g.get_mpq_t())), 0) << "not canonical";
  }
}

// Denominators whose odd parts are 1 or one same odd number (a shadow point's coordinate and the
// midpoints of it with dyadic corners) take the fast path, others GMP's; both must give GMP's
// canonical rational, also where the sum shares factors with the odd part (they cancel).
TEST(ExactGeometry, MeansOverOneOddDenominatorAreGmpsArithmetic) {
  std::mt19937_64 rng(12);
  std::uniform_int_distribution<long> num(-3000, 3000);
  std::uniform_int_distribution<int> shift(0, 90), pick(0, 4);
  const mpz_class big("1208925819614629174706189");  // odd, 80 bits (= 2^80 + 13)
  const mpz_class odds[] = {1, 3, 45, 1155, big, big * 3};
  for (int k = 0; k < 30000; ++k) {
    const int family = k % 3;  // per triple: odd parts from {1, O} for one O, or any
    const int o = 1 + static_cast<int>(rng() % 5);
    const auto value = [&] {
      mpz_class n = num(rng);
      if (k % 5 == 0) n *= odds[o];  // numerators sharing the odd part's factors
      mpz_class d = mpz_class(1) << shift(rng);
      const int which = family == 2 ? pick(rng) : (rng() % 2 ? o : 0);
      d *= odds[which];
      Rational q(n, d);
      q.canonicalize();
      return q;
    };
    const Rational a = value(), b = value(), c = value();
    Rational m;
    midpoint(m, a, b);
    Rational g = (a + b) / 2;
    ASSERT_EQ(mpz_cmp(mpq_numref(m.get_mpq_t()), mpq_numref(g.get_mpq_t())), 0) << a << " " << b;
    ASSERT_EQ(mpz_cmp(mpq_denref(m.get_mpq_t()), mpq_denref(g.get_mpq_t())), 0) << a << " " << b;
    mean3(m, a, b, c);
    g = (a + b + c) / 3;
    ASSERT_EQ(mpz_cmp(mpq_numref(m.get_mpq_t()), mpq_numref(g.get_mpq_t())), 0) << a << " " << b << " " << c;
    ASSERT_EQ(mpz_cmp(mpq_denref(m.get_mpq_t()), mpq_denref(g.get_mpq_t())), 0) << a << " " << b << " " << c;
  }
}

}  // namespace
}  // namespace guardspeed
