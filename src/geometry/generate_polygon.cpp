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
