#include "io/parse_number.h"

#include <cctype>

#include "error.h"

namespace guardspeed {

namespace {

constexpr std::size_t kMaxTokenLength = 4096;  // digits beyond this are not a floor plan
constexpr long kMaxExponent = 400;

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

std::string quoted(std::string_view token) {
  std::string t(token.substr(0, 40));
  if (token.size() > 40) t += "...";
  return "'" + t + "'";
}

bool is_non_finite_word(std::string_view token) {
  std::string t;
  for (char c : token) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  return t == "nan" || t == "inf" || t == "infinity";
}

void check_length(std::string_view token, const std::string& where) {
  if (token.size() > kMaxTokenLength)
    throw Error(where + ": coordinate token of " + std::to_string(token.size()) +
                " characters is too long");
}

}  // namespace

Rational parse_rational(std::string_view token, const std::string& where) {
  check_length(token, where);
  if (is_non_finite_word(token)) throw Error(where + ": non-finite coordinate " + quoted(token));
  std::string_view num = token, den = "1";
  if (auto slash = token.find('/'); slash != std::string_view::npos) {
    num = token.substr(0, slash);
    den = token.substr(slash + 1);
  }
  std::string_view digits = num;
  if (!digits.empty() && (digits[0] == '-' || digits[0] == '+')) digits.remove_prefix(1);
  if (!all_digits(digits) || !all_digits(den))
    throw Error(where + ": coordinate " + quoted(token) + " is not a number p/q");
  if (den.find_first_not_of('0') == std::string_view::npos)
    throw Error(where + ": coordinate " + quoted(token) + " has a zero denominator");
  const bool negative = !num.empty() && num[0] == '-';
  if (digits.size() <= 18 && den.size() <= 18) {  // fits in 64 bits: no string conversions
    long long p = 0, q = 0;
    for (char c : digits) p = p * 10 + (c - '0');
    for (char c : den) q = q * 10 + (c - '0');
    Rational r;
    mpz_set_si(r.get_num_mpz_t(), negative ? -p : p);
    mpz_set_si(r.get_den_mpz_t(), q);
    if (q != 1) r.canonicalize();
    return r;
  }
  mpz_class p(std::string(digits), 10), q(std::string(den), 10);
  if (negative) p = -p;
  Rational r(p, q);
  r.canonicalize();
  return r;
}

Rational parse_decimal(std::string_view token, const std::string& where) {
  check_length(token, where);
  if (is_non_finite_word(token)) throw Error(where + ": non-finite coordinate " + quoted(token));
  std::size_t i = 0;
  bool negative = false;
  if (i < token.size() && (token[i] == '+' || token[i] == '-')) negative = token[i++] == '-';
  std::string mantissa;
  std::size_t int_digits = 0, frac_digits = 0;
  while (i < token.size() && std::isdigit(static_cast<unsigned char>(token[i]))) {
    mantissa += token[i++];
    ++int_digits;
  }
  if (i < token.size() && token[i] == '.') {
    ++i;
    while (i < token.size() && std::isdigit(static_cast<unsigned char>(token[i]))) {
      mantissa += token[i++];
      ++frac_digits;
    }
  }
  if (int_digits + frac_digits == 0)
    throw Error(where + ": coordinate " + quoted(token) + " is not a number");
  long exponent = 0;
  if (i < token.size() && (token[i] == 'e' || token[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < token.size() && (token[i] == '+' || token[i] == '-')) exp_negative = token[i++] == '-';
    std::string_view e = token.substr(i);
    if (!all_digits(e) || e.size() > 6)
      throw Error(where + ": coordinate " + quoted(token) + " has a bad exponent");
    exponent = std::stol(std::string(e));
    if (exp_negative) exponent = -exponent;
    i = token.size();
  }
  if (i != token.size()) throw Error(where + ": coordinate " + quoted(token) + " is not a number");
  if (exponent > kMaxExponent || exponent < -kMaxExponent)
    throw Error(where + ": coordinate " + quoted(token) + " is out of range");
  mpz_class value(mantissa, 10);
  if (negative) value = -value;
  const long scale = exponent - static_cast<long>(frac_digits);
  mpz_class pow10;
  mpz_ui_pow_ui(pow10.get_mpz_t(), 10, static_cast<unsigned long>(scale < 0 ? -scale : scale));
  Rational r = scale < 0 ? Rational(value, pow10) : Rational(value * pow10);
  r.canonicalize();
  return r;
}

long parse_count(std::string_view token, const std::string& where, const std::string& what) {
  if (!all_digits(token)) throw Error(where + ": " + what + " " + quoted(token) + " is not a count");
  if (token.size() > 9) throw Error(where + ": " + what + " " + quoted(token) + " is too large (at most 999999999)");
  return std::stol(std::string(token));
}

}  // namespace guardspeed
