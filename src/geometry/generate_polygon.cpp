#include "geometry/generate_polygon.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "error.h"
#include "geometry/triangulate.h"
#include "io/validate_polygon.h"

namespace guardspeed {

Polygon random_star_polygon(int n, std::uint64_t seed, double radius) {
  if (n < 3) throw Error("random_star_polygon: n must be at least 3");
  std::mt19937_64 rng(seed);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::uniform_real_distribution<double> angle(0, 2 * M_PI), r(radius / 20, radius);
    std::vector<double> angles(n);
    for (double& a : angles) a = angle(rng);
    std::sort(angles.begin(), angles.end());
    RawPolygon raw;
    raw.source = "star-" + std::to_string(n) + "-" + std::to_string(seed);
    for (double a : angles) {
      const double rr = r(rng);
      raw.ring.push_back({Rational(std::lround(rr * std::cos(a))), Rational(std::lround(rr * std::sin(a)))});
    }
    try {
      Polygon p = validate_polygon(raw);
      triangulate_polygon(p);  // proves it simple
      return p;
    } catch (const Error&) {
      // rounding made it non-simple: draw again
    }
  }
  throw Error("random_star_polygon: no simple polygon in 100 draws (n too large for the radius?)");
}

namespace {

/// Exact angular order round the origin of integer points (neither the origin; |coordinates| <
/// 2^30, so cross products are exact in 64 bits): by half-plane (upper: y > 0, or y == 0 and
/// x > 0), then by the sign of the cross product.
bool angle_less(const std::array<long long, 2>& a, const std::array<long long, 2>& b) {
  const auto upper = [](const std::array<long long, 2>& p) { return p[1] > 0 || (p[1] == 0 && p[0] > 0); };
  if (upper(a) != upper(b)) return upper(a);
  return (a[0]) * b[1] - (a[1]) * b[0] > 0;
}

bool same_direction(const std::array<long long, 2>& a, const std::array<long long, 2>& b) {
  return (a[0]) * b[1] == (a[1]) * b[0] &&
         (a[0] > 0) == (b[0] > 0) && (a[1] > 0) == (b[1] > 0);
}

}  // namespace

Polygon star_polygon(int n, std::uint64_t seed, double radius) {
  if (n < 3) throw Error("star_polygon: n must be at least 3");
  if (!(radius >= 1) || radius > 1e15) throw Error("star_polygon: the radius must be between 1 and 1e15");
  // Integer points are drawn at radii up to big = radius * 2^k in [2^29, 2^30) (cross products of
  // two stay below 2^61, exact in 64 bits; ~10^17 directions, plenty for any n), then scaled by
  // 2^-k: exact, and exact as doubles.
  int k = 0;
  while (radius * std::ldexp(1.0, k) < std::ldexp(1.0, 29)) ++k;
  while (radius * std::ldexp(1.0, k) >= std::ldexp(1.0, 30)) --k;
  const double big = radius * std::ldexp(1.0, k);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), r(big / 20, big);
  std::vector<std::array<long long, 2>> pts;
  pts.reserve(static_cast<std::size_t>(n) + n / 8 + 16);
  for (int round = 0; round < 64; ++round) {
    while (static_cast<int>(pts.size()) < n + n / 16 + 8) {
      const double a = angle(rng), rr = r(rng);
      const std::array<long long, 2> p{std::llround(rr * std::cos(a)), std::llround(rr * std::sin(a))};
      if (p[0] != 0 || p[1] != 0) pts.push_back(p);
    }
    std::sort(pts.begin(), pts.end(), angle_less);
    // one point per direction (the farthest would do as well: keep the first drawn order's first)
    std::vector<std::array<long long, 2>> kept;
    for (const auto& p : pts)
      if (kept.empty() || !same_direction(kept.back(), p)) kept.push_back(p);
    if (static_cast<int>(kept.size()) >= n) {
      // n of them, evenly spread over the sorted order, so the angular gaps stay small
      std::vector<std::array<long long, 2>> chosen;
      chosen.reserve(n);
      for (int i = 0; i < n; ++i) chosen.push_back(kept[static_cast<std::size_t>(i) * kept.size() / n]);
      // every turn round the origin strictly counter-clockwise and below pi: star-shaped, simple
      bool ok = true;
      for (int i = 0; i < n && ok; ++i) {
        const auto &a = chosen[i], &b = chosen[(i + 1) % n];
        ok = (a[0]) * b[1] - (a[1]) * b[0] > 0;
      }
      if (ok) {
        RawPolygon raw;
        raw.source = "star-" + std::to_string(n) + "-" + std::to_string(seed);
        mpz_class two(1);
        two <<= std::abs(k);
        const Rational unit = k > 0 ? Rational(mpz_class(1), two) : Rational(two);
        for (const auto& p : chosen)
          raw.ring.push_back({Rational(mpz_class(std::to_string(p[0]))) * unit, Rational(mpz_class(std::to_string(p[1]))) * unit});
        return validate_polygon(raw);
      }
    }
    pts = std::move(kept);  // too few directions (or a gap of pi or more): draw more
  }
  throw Error("star_polygon: could not draw " + std::to_string(n) + " directions");
}

namespace {

std::string decimal(const Rational& q) {
  mpz_class den = q.get_den();
  int a = 0, b = 0;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 2)) den /= 2, ++a;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 5)) den /= 5, ++b;
  if (den != 1) throw Error("polygon_wkt: " + q.get_str() + " has no finite decimal");
  const int digits = std::max(a, b);
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(digits));
  const mpz_class scaled = q.get_num() * (scale / q.get_den());
  std::string s = mpz_class(abs(scaled)).get_str();
  if (digits > 0) {
    if (static_cast<int>(s.size()) <= digits) s.insert(0, digits + 1 - s.size(), '0');
    s.insert(s.size() - digits, ".");
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return (scaled < 0 ? "-" : "") + s;
}

void ring_text(std::string& out, const std::vector<Point>& ring, const Rational& scale) {
  out += "(";
  for (std::size_t i = 0; i <= ring.size(); ++i) {
    const Point& p = ring[i % ring.size()];
    out += (i ? ", " : "") + decimal(p.x * scale) + " " + decimal(p.y * scale);
  }
  out += ")";
}

}  // namespace

std::string polygon_wkt(const Polygon& polygon) {
  // A validated polygon holds the input's coordinates times 2^frame_exponent: undo it, exactly.
  mpz_class two(1);
  const int e = std::abs(polygon.frame_exponent);
  two <<= e;
  const Rational scale = polygon.frame_exponent > 0 ? Rational(mpz_class(1), two) : Rational(two);
  std::string out = "POLYGON(";
  ring_text(out, polygon.vertices, scale);
  for (const auto& hole : polygon.holes) {
    out += ", ";
    ring_text(out, hole, scale);
  }
  return out + ")\n";
}

Polygon random_comb_polygon(int teeth, std::uint64_t seed) {
  if (teeth < 1) throw Error("random_comb_polygon: at least one tooth");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<long> width(1, 6), gap(1, 6), height(2, 30);
  std::vector<long> xs, ws, hs;
  long x = 0;
  for (int t = 0; t < teeth; ++t) {
    if (t > 0) x += gap(rng);
    xs.push_back(x);
    ws.push_back(width(rng));
    hs.push_back(height(rng));
    x += ws.back();
  }
  RawPolygon raw;
  raw.source = "comb-" + std::to_string(teeth) + "-" + std::to_string(seed);
  auto add = [&](long px, long py) { raw.ring.push_back({Rational(px), Rational(py)}); };
  add(0, 0);
  add(x, 0);
  for (int t = teeth - 1; t >= 0; --t) {
    if (t < teeth - 1) add(xs[t] + ws[t], 1);
    add(xs[t] + ws[t], hs[t]);
    add(xs[t], hs[t]);
    if (t > 0) add(xs[t], 1);
  }
  return validate_polygon(raw);
}

namespace {

/// The rectangle [0, w] x [0, h] with alcoves of random widths and depths off its bottom and
/// top walls (alternately), counter-clockwise.
std::vector<Point> room_with_alcoves(long w, long h, int alcoves, std::mt19937_64& rng) {
  std::vector<std::array<long, 3>> bottom, top;  // (x0, x1, depth)
  const long slot = w / (alcoves / 2 + 2);
  std::uniform_int_distribution<long> depth(h / 8 + 1, h / 3 + 2);
  for (int a = 0; a < alcoves; ++a) {
    const long k = a / 2 + 1;
    std::uniform_int_distribution<long> width(slot / 4 + 1, slot / 2 + 1);
    const long x0 = k * slot, x1 = x0 + width(rng);
    (a % 2 == 0 ? bottom : top).push_back({x0, x1, depth(rng)});
  }
  std::vector<Point> ring;
  auto add = [&](long x, long y) { ring.push_back({Rational(x), Rational(y)}); };
  add(0, 0);
  for (const auto& [x0, x1, d] : bottom) add(x0, 0), add(x0, -d), add(x1, -d), add(x1, 0);
  add(w, 0);
  add(w, h);
  for (auto it = top.rbegin(); it != top.rend(); ++it) {
    const auto& [x0, x1, d] = *it;
    add(x1, h), add(x1, h + d), add(x0, h + d), add(x0, h);
  }
  add(0, h);
  return ring;
}

/// A convex pillar of 3, 4 or 6 corners inside the box [x0, x1] x [y0, y1], clockwise.
std::vector<Point> pillar(double x0, double y0, double x1, double y1, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 2);
  std::uniform_real_distribution<double> turn(0, 2 * M_PI);
  const int corners = std::array<int, 3>{3, 4, 6}[kind(rng)];
  const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2, r = 0.35 * std::min(x1 - x0, y1 - y0);
  const double phase = turn(rng);
  std::vector<Point> ring;
  for (int k = corners - 1; k >= 0; --k) {
    const double a = phase + 2 * M_PI * k / corners;
    ring.push_back({Rational(std::lround(cx + r * std::cos(a))), Rational(std::lround(cy + r * std::sin(a)))});
  }
  return ring;
}

Polygon validated(RawPolygon raw) {
  Polygon p = validate_polygon(std::move(raw));
  triangulate_polygon(p);  // proves the rings simple and disjoint
  return p;
}

}  // namespace

Polygon random_pillared_room(int pillars, int alcoves, std::uint64_t seed) {
  if (pillars < 0 || alcoves < 0) throw Error("random_pillared_room: counts must not be negative");
  std::mt19937_64 rng(seed);
  const int cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(2.0 * pillars)))),
            rows = std::max(1, (pillars + cols - 1) / cols);
  const long cell = 1000, w = cols * cell, h = rows * cell;
  RawPolygon raw;
  raw.source = "pillars-" + std::to_string(pillars) + "-" + std::to_string(seed);
  raw.ring = room_with_alcoves(w, h, alcoves, rng);
  for (int k = 0; k < pillars; ++k) {
    const int c = k % cols, r = k / cols;
    raw.holes.push_back(pillar(c * cell, r * cell, (c + 1) * cell, (r + 1) * cell, rng));
  }
  return validated(std::move(raw));
}

Polygon random_corridor_loop(int alcoves, int pillars, std::uint64_t seed) {
  if (pillars < 0 || alcoves < 0) throw Error("random_corridor_loop: counts must not be negative");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<long> size(3000, 6000), corridor(300, 700);
  const long w = size(rng), h = size(rng) / 2 + 1500, c = corridor(rng), wide = 2 * c + 800;
  RawPolygon raw;
  raw.source = "loop-" + std::to_string(alcoves) + "-" + std::to_string(seed);
  raw.ring = room_with_alcoves(w, h, alcoves, rng);
  // The core, clockwise: a corridor of width c all round, wider on the right for the pillars.
  const long x0 = c, y0 = c, x1 = w - (pillars > 0 ? wide : c), y1 = h - c;
  raw.holes.push_back({{Rational(x0), Rational(y0)}, {Rational(x0), Rational(y1)}, {Rational(x1), Rational(y1)},
                       {Rational(x1), Rational(y0)}});
  const double band = static_cast<double>(h - 2 * c) / std::max(1, pillars);
  for (int k = 0; k < pillars; ++k)
    raw.holes.push_back(pillar(x1 + c / 2, c + k * band, w - c / 2, c + (k + 1) * band, rng));
  return validated(std::move(raw));
}

}  // namespace guardspeed
