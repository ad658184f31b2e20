#include "strategy/verify_strategy.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "geometry/exact_geometry.h"

namespace guardspeed {

namespace {

constexpr double kPi = 3.14159265358979323846;

Point exact(double x, double y) { return Point{Rational(x), Rational(y)}; }


/// Smallest feature of a cell: its shortest edge, or the smallest distance between a vertex and
/// an edge not incident to it.
double smallest_feature(const std::vector<Point>& ring) {
  const int m = static_cast<int>(ring.size());
  double f = 1e300;
  for (int i = 0; i < m; ++i) {
    const PointD a = to_double(ring[i]), b = to_double(ring[(i + 1) % m]);
    f = std::min(f, distance(a, b));
    for (int k = 0; k < m; ++k) {
      if (k == i || k == (i + 1) % m) continue;
      f = std::min(f, distance_to_segment(a, b, to_double(ring[k])));
    }
  }
  return f;
}

/// Double-precision point-in-polygon (even-odd), for ranking only.
bool inside_d(const std::vector<PointD>& ring, const PointD& p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const PointD &a = ring[i], &b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

}  // namespace

bool CellCheck::lipschitz_ok() const { return lipschitz_ratio <= bound * (1 + 1e-9); }

std::string verify_status_name(VerifyStatus status) {
  switch (status) {
    case VerifyStatus::kProved: return "proved";
    case VerifyStatus::kFailed: return "failed";
    case VerifyStatus::kUnproved: return "unproved";
    case VerifyStatus::kSkipped: return "skipped";
  }
  return "?";
}

VerifyStatus verify_status_of(ProofVerdict verdict) {
  return verdict == ProofVerdict::kProved   ? VerifyStatus::kProved
         : verdict == ProofVerdict::kFailed ? VerifyStatus::kFailed
                                            : VerifyStatus::kUnproved;
}

void accumulate(CellCheck& total, const CellCheck& cell) {
  const bool first = total.cells++ == 0;
  const auto rank = [](ProofVerdict v) { return v == ProofVerdict::kFailed ? 2 : v == ProofVerdict::kUnproved ? 1 : 0; };
  if (first || rank(cell.proof) > rank(total.proof)) {
    total.proof = cell.proof;
    total.reason = cell.reason;
  }
  total.subcells += cell.subcells;
  total.sampled = total.sampled || cell.sampled;
  total.samples += cell.samples;
  total.violations += cell.violations;
  // Keep the cell whose ratio is the largest share of its own bound (static cells: bound 0).
  const auto share = [](const CellCheck& c) {
    return c.bound > 0 ? c.lipschitz_ratio / c.bound : c.lipschitz_ratio > 0 ? 1e300 : 0.0;
  };
  if (first || share(cell) > share(total)) {
    total.lipschitz_ratio = cell.lipschitz_ratio;
    total.bound = cell.bound;
  }
  if (!total.counterexample && cell.counterexample) {
    total.counterexample = cell.counterexample;
    total.counterexample_guard = cell.counterexample_guard;
  }
}

double length_outside(const std::vector<Point>& ring_exact, const PointD& a, const PointD& b) {
  std::vector<PointD> ring;
  for (const Point& p : ring_exact) ring.push_back(to_double(p));
  std::vector<double> ts{0, 1};
  const double dx = b.x - a.x, dy = b.y - a.y;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const PointD &c = ring[i], &d = ring[(i + 1) % ring.size()];
    const double ex = d.x - c.x, ey = d.y - c.y, den = dx * ey - dy * ex;
    if (den == 0) continue;
    const double t = ((c.x - a.x) * ey - (c.y - a.y) * ex) / den;
    const double s = ((c.x - a.x) * dy - (c.y - a.y) * dx) / den;
    if (t > 0 && t < 1 && s >= 0 && s <= 1) ts.push_back(t);
  }
  std::sort(ts.begin(), ts.end());
  double out = 0;
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    const double tm = (ts[k] + ts[k + 1]) / 2;
    if (!inside_d(ring, {a.x + tm * dx, a.y + tm * dy})) out += (ts[k + 1] - ts[k]);
  }
  return out * std::hypot(dx, dy);
}

std::vector<std::vector<Point>> cell_samples(const CellStrategy& strategy, const VerifyOptions& options) {
  const GuardCell& cell = strategy.cell();
  const std::vector<Point>& ring = cell.ring;
  const int m = static_cast<int>(ring.size());
  const BoxD box = bounding_box(ring);
  const double feature = smallest_feature(ring);
  const bool mobile = cell.kind == GuardKind::kMobile;
  // A static guard's cell is proved by the exact kernel test in verify_cell; its samples are a
  // light second check: a 4 x 4 grid, three points just inside each edge, one circle of 8 round
  // each reflex vertex.
  const int grid = mobile ? std::max(16, options.grid_samples) : 16;
  const double w = box.x1 - box.x0, h = box.y1 - box.y0;
  const double step = std::sqrt(w * h / grid);
  std::vector<std::vector<Point>> chains;
  // A new chain with room for its points (growing a vector of exact points re-initialises each
  // moved coordinate).
  auto new_chain = [&chains](std::size_t expected) -> std::vector<Point>& {
    chains.emplace_back().reserve(expected);
    return chains.back();
  };
  // The grid, as rows and columns.
  const int nx = std::max(2, static_cast<int>(std::ceil(w / step)) + 1);
  const int ny = std::max(2, static_cast<int>(std::ceil(h / step)) + 1);
  auto grid_point = [&](int i, int j) {
    return exact(box.x0 + w * i / (nx - 1), box.y0 + h * j / (ny - 1));
  };
  for (int j = 0; j < ny; ++j) {
    std::vector<Point>& row = new_chain(nx);
    for (int i = 0; i < nx; ++i) row.push_back(grid_point(i, j));
  }
  for (int i = 0; i < nx; ++i) {
    std::vector<Point>& column = new_chain(ny);
    for (int j = 0; j < ny; ++j) column.push_back(grid_point(i, j));
  }
  // The boundary, and a copy just inside it.
  for (int e = 0; e < m; ++e) {
    const PointD a = to_double(ring[e]), b = to_double(ring[(e + 1) % m]);
    const double len = distance(a, b);
    const int k = mobile ? std::max(8, static_cast<int>(len / step) + 1) : 4;
    const double inward = 0.01 * feature;
    const double nxv = -(b.y - a.y) / len, nyv = (b.x - a.x) / len;  // left normal: inside (CCW)
    std::vector<Point> on, in;
    on.reserve(k + 1);
    in.reserve(k);
    on.push_back(ring[e]);
    for (int s = 1; s < k; ++s) {
      const double t = static_cast<double>(s) / k;
      const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
      on.push_back(exact(x, y));
      in.push_back(exact(x + inward * nxv, y + inward * nyv));
    }
    on.push_back(ring[(e + 1) % m]);
    if (mobile) chains.push_back(std::move(on));
    chains.push_back(std::move(in));
  }
  // The grid refined where the smallest feature is: round every vertex, a 9 x 9 grid of spacing
  // half the smallest feature (the vertex-edge distance or edge length that defines it).
  if (mobile)
    for (int v = 0; v < m; ++v) {
      const PointD c = to_double(ring[v]);
      for (int j = -4; j <= 4; ++j) {
        std::vector<Point>& row = new_chain(9);
        for (int i = -4; i <= 4; ++i) row.push_back(exact(c.x + 0.5 * feature * i, c.y + 0.5 * feature * j));
      }
    }
  // Circles round every reflex vertex (where sight is lost).
  for (int v = 0; v < m; ++v) {
    if (orientation(ring[(v + m - 1) % m], ring[v], ring[(v + 1) % m]) >= 0) continue;
    const PointD c = to_double(ring[v]);
    const int around = mobile ? 24 : 8;
    for (double f : {0.02, 0.1, 0.3}) {
      if (!mobile && f != 0.1) continue;
      std::vector<Point>& circle = new_chain(around + 1);
      for (int s = 0; s <= around; ++s) {
        const double a = 2 * kPi * s / around;
        circle.push_back(exact(c.x + f * feature * std::cos(a), c.y + f * feature * std::sin(a)));
      }
    }
  }
  // Each shadow ray and its dynamic zone: lines parallel to the ray at offsets, lines across it,
  // and circles round the corner.
  for (std::size_t j = 0; j < strategy.shadows().size(); ++j) {
    const Shadow& s = strategy.shadows()[j];
    const double r = j < cell.radii.size() ? cell.radii[j] : 0;
    if (!(r > 0)) continue;
    const PointD c = to_double(s.corner), e = to_double(s.end);
    const double len = distance(c, e);
    const double ux = len > 0 ? (e.x - c.x) / len : 1, uy = len > 0 ? (e.y - c.y) / len : 0;
    const double offsets[] = {-1.05, -1, -0.98, -0.9, -0.75, -0.5, -0.25, -0.1, -0.02, 0,
                              0.02,  0.1, 0.25, 0.5,  0.75,  0.9,  0.98,  1,    1.05};
    const int along = 24;
    for (double o : offsets) {  // parallel lines
      std::vector<Point>& line = new_chain(along + 1);
      for (int a = 0; a <= along; ++a) {
        const double t = len * a / along;
        line.push_back(exact(c.x + t * ux - o * r * uy, c.y + t * uy + o * r * ux));
      }
    }
    for (int a = 0; a <= along; ++a) {  // lines across
      const double t = len * a / along;
      std::vector<Point>& line = new_chain(std::size(offsets));
      for (double o : offsets) line.push_back(exact(c.x + t * ux - o * r * uy, c.y + t * uy + o * r * ux));
    }
    for (double f : {0.02, 0.25, 0.5, 0.75, 0.98, 1.0, 1.05}) {
      std::vector<Point>& circle = new_chain(49);
      for (int a = 0; a <= 48; ++a) {
        const double ang = 2 * kPi * a / 48;
        circle.push_back(exact(c.x + f * r * std::cos(ang), c.y + f * r * std::sin(ang)));
      }
    }
  }
  // Where sight is lost: x crossing the shadow line that a reflex vertex v casts from where the
  // guard stands. For guard positions along every spoke (and the hub), sample the line from v
  // away from the guard, on it and just beside it, at distances growing geometrically from v.
  if (mobile) {
    std::vector<PointD> stands{to_double(cell.roadmap.hub)};
    for (std::size_t j = 0; j < cell.roadmap.spokes.size(); ++j)
      for (double f : {0.001, 0.01, 0.05, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 1.0})
        stands.push_back(strategy.point_at_d({static_cast<int>(j), f * strategy.spoke_length(static_cast<int>(j))}));
    const double diag = std::hypot(w, h);
    for (int v = 0; v < m; ++v) {
      if (orientation(ring[(v + m - 1) % m], ring[v], ring[(v + 1) % m]) >= 0) continue;
      const PointD c = to_double(ring[v]);
      for (const PointD& p : stands) {
        const double len = distance(c, p);
        if (!(len > 0)) continue;
        const double ux = (c.x - p.x) / len, uy = (c.y - p.y) / len;
        const std::size_t count =
            diag > 1e-3 * feature ? static_cast<std::size_t>(std::log(diag / (1e-3 * feature)) / std::log(1.6)) + 2 : 1;
        for (double side : {-1.0, 0.0, 1.0}) {
          std::vector<Point>& line = new_chain(count);
          for (double t = 1e-3 * feature; t < diag; t *= 1.6) {
            const double off = side * 1e-3 * t;
            line.push_back(exact(c.x + t * ux - off * uy, c.y + t * uy + off * ux));
          }
        }
      }
    }
  }
  return chains;
}

CellCheck verify_cell(const CellStrategy& strategy, const VerifyOptions& options) {
  CellProof proof = prove_cell(strategy, options.proof);
  CellCheck check;
  if (proof.verdict == ProofVerdict::kUnproved) check = sample_cell(strategy, options);
  check.proof = proof.verdict;
  check.reason = proof.reason;
  check.subcells = proof.subcells;
  check.bound = strategy.cell().speed_ratio;
  if (proof.verdict != ProofVerdict::kUnproved) {
    check.lipschitz_ratio = proof.lipschitz;
    check.counterexample = proof.counterexample;
    check.counterexample_guard = proof.counterexample_guard;
  }
  check.certificate = std::move(proof.certificate);
  return check;
}

CellCheck sample_cell(const CellStrategy& strategy, const VerifyOptions& options) {
  const GuardCell& cell = strategy.cell();
  const std::vector<Point>& ring = cell.ring;
  const FilteredRing& fring = strategy.ring();
  CellCheck check;
  check.sampled = true;
  check.bound = cell.speed_ratio;
  const BoxD box = bounding_box(ring);
  const double scale = std::hypot(box.x1 - box.x0, box.y1 - box.y0);
  double worst = -1;
  if (cell.kind == GuardKind::kStatic) {
    // A point sees all of a simple polygon exactly when it lies on the inner side of (or on)
    // every edge's line: the kernel. Exact, and a proof for the whole cell.
    for (std::size_t e = 0; e < ring.size(); ++e)
      if (orientation(ring[e], ring[(e + 1) % ring.size()], cell.position) < 0) ++check.violations;
  }
  for (const std::vector<Point>& chain : cell_samples(strategy, options)) {
    bool have_prev = false;
    RoadmapPosition prev_pos;
    const Point* prev = nullptr;
    PointD prev_d;
    for (const Point& x : chain) {
      const PointD xd = to_double(x);
      if (fring.locate(x, xd) < 0) {
        have_prev = false;
        continue;
      }
      ++check.samples;
      const RoadmapPosition pos = strategy.position_of(x, xd);
      const Point g = strategy.point_at(pos);
      const PointD gd = to_double(g);
      if (!fring.contains_segment(x, xd, g, gd)) {
        ++check.violations;
        const double out = length_outside(ring, xd, gd);
        if (out > worst) {
          worst = out;
          check.counterexample = x;
          check.counterexample_guard = g;
        }
      }
      if (have_prev && fring.contains_segment(*prev, prev_d, x, xd)) {
        const double d = std::hypot(xd.x - prev_d.x, xd.y - prev_d.y);
        // The map is evaluated in floating point: discount its rounding (relative 1e-12 of the cell).
        const double moved = std::max(0.0, strategy.roadmap_distance(prev_pos, pos) - 1e-12 * scale);
        if (d > 0) check.lipschitz_ratio = std::max(check.lipschitz_ratio, moved / d);
      }
      have_prev = true;
      prev_pos = pos;
      prev = &x;
      prev_d = xd;
    }
  }
  return check;
}

}  // namespace guardspeed
