#include "io/nest_outlines.h"

#include <algorithm>
#include <numeric>

#include "error.h"

namespace guardspeed {

namespace {

int sign_of_orientation(const Point& a, const Point& b, const Point& c) {
  const Rational d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sgn(d);
}

bool on_segment(const Point& a, const Point& b, const Point& p) {
  return sign_of_orientation(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

/// -1 outside, 0 on the boundary, 1 inside (crossing number, exact).
int side_of(const std::vector<Point>& ring, const Point& p) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point& a = ring[j];
    const Point& b = ring[i];
    if (on_segment(a, b, p)) return 0;
    if ((a.y > p.y) != (b.y > p.y)) {
      // p.x < the crossing's x, as a sign: orientation of (a, b, p) against the edge's direction.
      const int o = sign_of_orientation(a, b, p);
      if ((b.y > a.y) ? o > 0 : o < 0) inside = !inside;
    }
  }
  return inside ? 1 : -1;
}

/// Whether segments ab and cd share a point.
bool segments_meet(const Point& a, const Point& b, const Point& c, const Point& d) {
  const int o1 = sign_of_orientation(a, b, c), o2 = sign_of_orientation(a, b, d);
  const int o3 = sign_of_orientation(c, d, a), o4 = sign_of_orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
  bool holds(const Box& o) const { return x0 <= o.x0 && o.x1 <= x1 && y0 <= o.y0 && o.y1 <= y1; }
};

}  // namespace

std::vector<RawPolygon> nest_outlines(std::vector<Outline> outlines, const std::string& where) {
  const std::size_t k = outlines.size();
  std::vector<double> area(k);
  std::vector<Box> box(k);
  for (std::size_t i = 0; i < k; ++i) {
    std::vector<Point>& r = outlines[i].ring;
    if (r.size() > 1 && r.front() == r.back()) r.pop_back();
    if (r.size() < 3)
      throw Error(where + ": outline " + outlines[i].name + " has " + std::to_string(r.size()) +
                  " distinct vertices; a wall outline needs at least 3");
    double a = 0;
    Box b{r[0].x.get_d(), r[0].y.get_d(), r[0].x.get_d(), r[0].y.get_d()};
    for (std::size_t v = 0; v < r.size(); ++v) {
      const PointD p = to_double(r[v]), q = to_double(r[(v + 1) % r.size()]);
      a += p.x * q.y - q.x * p.y;
      b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)};
    }
    area[i] = std::abs(a) / 2;
    box[i] = b;
  }
  std::vector<std::size_t> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area[a] > area[b]; });
  const auto crossing = [&](std::size_t i, std::size_t j) {
    return Error(where + ": outlines " + outlines[i].name + " and " + outlines[j].name +
                 " cross or touch (overlapping rooms): each closed outline must lie inside another or apart from it");
  };
  // Whether outline i (not larger) lies inside outline j; an Error when they cross or touch.
  const auto inside = [&](std::size_t i, std::size_t j) {
    if (!box[j].overlaps(box[i])) return false;
    int in = 0, out = 0;
    for (const Point& p : outlines[i].ring) {
      const int s = side_of(outlines[j].ring, p);
      if (s == 0) throw crossing(i, j);
      (s > 0 ? in : out)++;
      if (in && out) throw crossing(i, j);
    }
    // Every vertex on one side: the outlines may still cross between vertices.
    const auto& a = outlines[i].ring;
    const auto& b = outlines[j].ring;
    for (std::size_t u = 0; u < a.size(); ++u) {
      const Point& p = a[u];
      const Point& q = a[(u + 1) % a.size()];
      const Box e{std::min(p.x.get_d(), q.x.get_d()), std::min(p.y.get_d(), q.y.get_d()),
                  std::max(p.x.get_d(), q.x.get_d()), std::max(p.y.get_d(), q.y.get_d())};
      if (!e.overlaps(box[j])) continue;
      for (std::size_t v = 0; v < b.size(); ++v)
        if (segments_meet(p, q, b[v], b[(v + 1) % b.size()])) throw crossing(i, j);
    }
    return in > 0;
  };
  std::vector<int> parent(k, -1), depth(k, 0);
  for (std::size_t t = 0; t < k; ++t) {
    const std::size_t i = order[t];
    // The smallest larger outline holding i is its parent; every larger one is tested, so that
    // any crossing is found.
    for (std::size_t s = t; s-- > 0;) {
      const std::size_t j = order[s];
      if (inside(i, j) && parent[i] < 0) parent[i] = static_cast<int>(j);
    }
    depth[i] = parent[i] < 0 ? 0 : depth[parent[i]] + 1;
  }
  std::vector<RawPolygon> plans;
  std::vector<int> plan_of(k, -1);
  for (std::size_t i = 0; i < k; ++i)
    if (depth[i] % 2 == 0) {
      plan_of[i] = static_cast<int>(plans.size());
      plans.emplace_back();
      plans.back().name = outlines[i].name;
      plans.back().ring = outlines[i].ring;
    }
  for (std::size_t i = 0; i < k; ++i)
    if (depth[i] % 2 == 1) plans[plan_of[parent[i]]].holes.push_back(std::move(outlines[i].ring));
  return plans;
}

}  // namespace guardspeed
