#include "geometry/dyadic.h"

#include <cstddef>

namespace guardspeed {
namespace {

/// Scratch integers of one thread, reused call after call (no allocation once warm).
struct Scratch {
  mpz_t acc, term, odd[3], common, g;
  Scratch() {
    mpz_init(acc);
    mpz_init(term);
    for (mpz_t& o : odd) mpz_init(o);
    mpz_init(common);
    mpz_init(g);
  }
  ~Scratch() {
    mpz_clear(acc);
    mpz_clear(term);
    for (mpz_t& o : odd) mpz_clear(o);
    mpz_clear(common);
    mpz_clear(g);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

/// out = (q[0] + ... + q[k-1]) / 2^halve, canonical, without GMP's rational addition, when the
/// denominators' odd parts are 1 or one same odd number O (every coordinate read from a file
/// of doubles or decimals, the prover's midpoints of them, and of one shadow point with them).
/// Writing den(q_i) = O_i 2^(e_i): over the common denominator O 2^E the numerator is
/// N = sum of num(q_i) 2^(E - e_i) (times O where O_i = 1). Its common factors with O 2^E are
/// those with 2^E (trailing zeros, a shift) and with O, which only arise when two or more of
/// the q_i have the odd part O (with one, N = num(q_j) 2^x mod any prime p | O, and num(q_j)
/// is prime to O): then one gcd of N with O. False (out untouched) when two odd parts differ.
bool sum_over_common_odd(Rational& out, const Rational* const* q, int k, unsigned long halve) {
  Scratch& s = scratch();
  unsigned long e[3], emax = 0;
  int with_odd = 0, first = -1;
  for (int i = 0; i < k; ++i) {
    const mpz_srcptr den = mpq_denref(q[i]->get_mpq_t());
    e[i] = mpz_scan1(den, 0);
    if (e[i] > emax) emax = e[i];
    if (mpz_sizeinbase(den, 2) == e[i] + 1) continue;  // a power of two
    mpz_fdiv_q_2exp(s.odd[i], den, e[i]);
    if (first >= 0 && mpz_cmp(s.odd[i], s.odd[first]) != 0) return false;
    if (first < 0) first = i;
    ++with_odd;
  }
  mpz_set_ui(s.acc, 0);
  for (int i = 0; i < k; ++i) {
    const mpz_srcptr num = mpq_numref(q[i]->get_mpq_t());
    const mpz_srcptr den = mpq_denref(q[i]->get_mpq_t());
    if (with_odd > 0 && mpz_sizeinbase(den, 2) == e[i] + 1) {  // odd part 1: times O
      mpz_mul(s.term, num, s.odd[first]);
      mpz_mul_2exp(s.term, s.term, emax - e[i]);
    } else {
      mpz_mul_2exp(s.term, num, emax - e[i]);
    }
    mpz_add(s.acc, s.acc, s.term);
  }
  mpz_ptr on = mpq_numref(out.get_mpq_t()), od = mpq_denref(out.get_mpq_t());
  if (mpz_sgn(s.acc) == 0) {
    mpq_set_ui(out.get_mpq_t(), 0, 1);
    return true;
  }
  if (with_odd > 0) mpz_set(s.common, s.odd[first]);
  else mpz_set_ui(s.common, 1);
  if (with_odd >= 2) {
    mpz_gcd(s.g, s.acc, s.common);
    if (mpz_cmp_ui(s.g, 1) != 0) {
      mpz_divexact(s.acc, s.acc, s.g);
      mpz_divexact(s.common, s.common, s.g);
    }
  }
  const unsigned long ebits = emax + halve;
  const unsigned long zeros = mpz_scan1(s.acc, 0);
  const unsigned long t = zeros < ebits ? zeros : ebits;
  mpz_fdiv_q_2exp(on, s.acc, t);  // exact: t trailing zeros
  mpz_mul_2exp(od, s.common, ebits - t);
  return true;
}

}  // namespace

void midpoint(Rational& out, const Rational& a, const Rational& b) {
  const Rational* q[2] = {&a, &b};
  if (sum_over_common_odd(out, q, 2, 1)) return;
  mpq_add(out.get_mpq_t(), a.get_mpq_t(), b.get_mpq_t());
  mpq_div_2exp(out.get_mpq_t(), out.get_mpq_t(), 1);
}

void mean3(Rational& out, const Rational& a, const Rational& b, const Rational& c) {
  const Rational* q[3] = {&a, &b, &c};
  if (!sum_over_common_odd(out, q, 3, 0)) {
    mpq_add(out.get_mpq_t(), a.get_mpq_t(), b.get_mpq_t());
    mpq_add(out.get_mpq_t(), out.get_mpq_t(), c.get_mpq_t());
  }
  // The sum n / d is canonical (gcd(n, d) = 1), so gcd(n, 3 d) = gcd(n, 3), and 3 is prime: a
  // third of it is (n / 3) / d or n / (3 d), canonical either way, without a gcd.
  mpz_ptr num = mpq_numref(out.get_mpq_t()), den = mpq_denref(out.get_mpq_t());
  if (mpz_divisible_ui_p(num, 3))
    mpz_divexact_ui(num, num, 3);
  else
    mpz_mul_ui(den, den, 3);
}

}  // namespace guardspeed
