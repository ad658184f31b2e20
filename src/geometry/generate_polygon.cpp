#include "geometry/generate_polygon.h"

#include <algorithm>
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

}  // namespace guardspeed
