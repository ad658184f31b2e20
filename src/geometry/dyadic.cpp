#include "geometry/dyadic.h"

#include <algorithm>

namespace guardspeed {
namespace {

/// The exponent e with den(q) = 2^e, or -1 when den(q) is not a power of two.
long dyadic_exponent(const Rational& q) {
  const mpz_srcptr den = mpq_denref(q.get_mpq_t());
  const std::size_t bits = mpz_sizeinbase(den, 2);
  return mpz_scan1(den, 0) == bits - 1 ? static_cast<long>(bits) - 1 : -1;
}

/// out = num / 2^e in canonical form (num is changed).
void set_dyadic(Rational& out, mpz_t num, long e) {
  if (mpz_sgn(num) == 0) {
    mpq_set_ui(out.get_mpq_t(), 0, 1);
    return;
  }
  const long zeros = static_cast<long>(mpz_scan1(num, 0));
  const long t = zeros < e ? zeros : e;
  mpz_fdiv_q_2exp(num, num, static_cast<unsigned long>(t));  // exact: t trailing zeros
  mpz_swap(mpq_numref(out.get_mpq_t()), num);
  mpz_set_ui(mpq_denref(out.get_mpq_t()), 1);
  mpz_mul_2exp(mpq_denref(out.get_mpq_t()), mpq_denref(out.get_mpq_t()), static_cast<unsigned long>(e - t));
}

/// acc = sum of num(terms[i]) * 2^(e - e_i): the terms over the common denominator 2^e.
struct Scratch {
  mpz_t acc, term;
  Scratch() {
    mpz_init(acc);
    mpz_init(term);
  }
  ~Scratch() {
    mpz_clear(acc);
    mpz_clear(term);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

/// acc += num(q) * 2^shift.
void add_shifted(mpz_t acc, mpz_t term, const Rational& q, long shift) {
  mpz_mul_2exp(term, mpq_numref(q.get_mpq_t()), static_cast<unsigned long>(shift));
  mpz_add(acc, acc, term);
}

}  // namespace

void midpoint(Rational& out, const Rational& a, const Rational& b) {
  const long ea = dyadic_exponent(a), eb = dyadic_exponent(b);
  if (ea < 0 || eb < 0) {
    mpq_add(out.get_mpq_t(), a.get_mpq_t(), b.get_mpq_t());
    mpq_div_2exp(out.get_mpq_t(), out.get_mpq_t(), 1);
    return;
  }
  Scratch& s = scratch();
  const long e = ea > eb ? ea : eb;
  mpz_set_ui(s.acc, 0);
  add_shifted(s.acc, s.term, a, e - ea);
  add_shifted(s.acc, s.term, b, e - eb);
  set_dyadic(out, s.acc, e + 1);
}

void mean3(Rational& out, const Rational& a, const Rational& b, const Rational& c) {
  const long ea = dyadic_exponent(a), eb = dyadic_exponent(b), ec = dyadic_exponent(c);
  if (ea < 0 || eb < 0 || ec < 0) {
    mpq_add(out.get_mpq_t(), a.get_mpq_t(), b.get_mpq_t());
    mpq_add(out.get_mpq_t(), out.get_mpq_t(), c.get_mpq_t());
  } else {
    Scratch& s = scratch();
    const long e = std::max({ea, eb, ec});
    mpz_set_ui(s.acc, 0);
    add_shifted(s.acc, s.term, a, e - ea);
    add_shifted(s.acc, s.term, b, e - eb);
    add_shifted(s.acc, s.term, c, e - ec);
    set_dyadic(out, s.acc, e);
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
