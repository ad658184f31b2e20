#include "strategy/simulate.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>

#include "error.h"
#include "stop.h"
#include "geodesic.h"
#include "geometry/exact_geometry.h"

namespace guardspeed {

namespace {

constexpr double kPi = 3.14159265358979323846;

Point exact(const PointD& p) { return Point{Rational(p.x), Rational(p.y)}; }


/// The intruder's world: the floor (the polygon, or the outer ring minus the holes), for exact
/// "stays inside" and line-of-sight tests. Cuts opening the holes are no walls.
struct World {
  FilteredRing polygon;
  std::vector<std::vector<Point>> holes;
  std::vector<BoxD> boxes;  // of the holes
  explicit World(const PolygonStrategy& s) : polygon(s.outer()), holes(s.holes()) {
    for (const auto& h : holes) boxes.push_back(bounding_box(h));
  }
  bool can_move(const Point& a, const Point& b) const { return sees(a, to_double(a), b, to_double(b)); }
  /// The closed segment [a, b] lies in the floor.
  bool sees(const Point& a, const PointD& ad, const Point& b, const PointD& bd) const {
    if (!polygon.contains_segment(a, ad, b, bd)) return false;
    for (std::size_t k = 0; k < holes.size(); ++k) {
      // A hole whose box the segment's box misses (clearly: doubles are truncated) is not entered.
      const BoxD& x = boxes[k];
      const auto below = [](double u, double v) { return u < v - 1e-12 * (std::fabs(u) + std::fabs(v)); };
      if (below(std::max(ad.x, bd.x), x.x0) || below(x.x1, std::min(ad.x, bd.x)) || below(std::max(ad.y, bd.y), x.y0) ||
          below(x.y1, std::min(ad.y, bd.y)))
        continue;
      if (!segment_avoids_interior(holes[k], a, b)) return false;
    }
    return true;
  }
  int locate(const Point& p) const {
    const int where = polygon.locate(p);
    if (where < 0) return -1;
    for (const auto& h : holes) {
      const int in = locate_in_polygon(h, p);
      if (in > 0) return -1;
      if (in == 0) return 0;
    }
    return where;
  }
};

/// Points of a cell the shadow-seeker may aim at: a coarse grid and points near its vertices.
std::vector<Point> seek_candidates(const CellStrategy& cell) {
  const std::vector<Point>& ring = cell.cell().ring;
  const BoxD box = bounding_box(ring);
  std::vector<Point> out;
  const int k = 14;
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j <= k; ++j) {
      const Point p = exact({box.x0 + (box.x1 - box.x0) * i / k, box.y0 + (box.y1 - box.y0) * j / k});
      if (cell.ring().locate(p) > 0) out.push_back(p);
    }
  const PointD c{(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2};
  for (const Point& v : ring) {  // a little inside each vertex, toward the box centre
    const PointD vd = to_double(v);
    for (double f : {0.02, 0.1}) {
      const Point p = exact({vd.x + f * (c.x - vd.x), vd.y + f * (c.y - vd.y)});
      if (cell.ring().locate(p) > 0) out.push_back(p);
    }
  }
  return out;
}

/// The point reached from `from` after moving `len` toward `to` (exact, from doubles; `to`
/// itself when it is nearer).
Point toward(const Point& from, const Point& to, double len) {
  const PointD a = to_double(from), b = to_double(to);
  const double d = distance(a, b);
  if (d <= len) return to;
  return exact({a.x + (b.x - a.x) * len / d, a.y + (b.y - a.y) * len / d});
}

/// The boundary walker: arc length along the polygon, counter-clockwise.
struct BoundaryWalk {
  std::vector<Point> ring;
  std::vector<double> cum;
  explicit BoundaryWalk(const std::vector<Point>& r) : ring(r) {
    cum.push_back(0);
    for (std::size_t i = 0; i < ring.size(); ++i)
      cum.push_back(cum.back() + distance(to_double(ring[i]), to_double(ring[(i + 1) % ring.size()])));
  }
  Point at(double s) const {
    s = std::fmod(s, cum.back());
    if (s < 0) s += cum.back();
    std::size_t i = std::upper_bound(cum.begin(), cum.end(), s) - cum.begin() - 1;
    i = std::min(i, ring.size() - 1);
    const double len = cum[i + 1] - cum[i];
    const double f = len > 0 ? std::clamp((s - cum[i]) / len, 0.0, 1.0) : 0.0;
    const Point &a = ring[i], &b = ring[(i + 1) % ring.size()];
    const Rational q(f);
    return Point{a.x + q * (b.x - a.x), a.y + q * (b.y - a.y)};
  }
};

}  // namespace

IntruderModel parse_intruder_model(const std::string& name) {
  std::string known;
  for (IntruderModel m : {IntruderModel::kRandomWalk, IntruderModel::kShadowSeeker, IntruderModel::kWallHugger,
                          IntruderModel::kPath}) {
    if (name == intruder_model_name(m)) return m;
    known += (known.empty() ? "" : ", ") + intruder_model_name(m);
  }
  throw Error("unknown intruder model '" + name + "' (" + known + ")");
}

std::string intruder_model_name(IntruderModel model) {
  switch (model) {
    case IntruderModel::kRandomWalk: return "random-walk";
    case IntruderModel::kShadowSeeker: return "shadow-seeker";
    case IntruderModel::kWallHugger: return "wall-hugger";
    case IntruderModel::kPath: return "path";
  }
  return "?";
}

std::vector<PointD> read_path_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open path file");
  std::vector<PointD> out;
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    double x, y;
    if (!(ss >> x)) continue;  // blank line
    std::string rest;
    if (!(ss >> y) || (ss >> rest) || !std::isfinite(x) || !std::isfinite(y))
      throw Error(path + ": line " + std::to_string(no) + ": expected two finite numbers 'x y'");
    out.push_back({x, y});
  }
  if (out.size() < 2) throw Error(path + ": a path needs at least two points");
  return out;
}

SimulationResult simulate(const PolygonStrategy& strategy, double evader_speed, const SimulationOptions& o) {
  if (!(o.speed_factor > 0) || !std::isfinite(o.speed_factor)) throw Error("--speed-factor must be a positive number");
  if (o.steps < 1 || o.steps > 10000000) throw Error("--steps must be between 1 and 10000000");
  if (strategy.size() == 0) throw Error("no guard cells to simulate");
  const World world(strategy);
  const BoxD box = bounding_box(strategy.polygon());
  const double diag = std::hypot(box.x1 - box.x0, box.y1 - box.y0);
  const double step = o.step_length > 0 ? o.step_length : diag / 1000;
  const double dt = step / evader_speed;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<double> turn(0, 0.4);

  // The start: the path's first point, or a seeded interior point of the start cell.
  Point x;
  int cell = -1;
  std::vector<Point> path;
  if (o.model == IntruderModel::kPath) {
    for (std::size_t i = 0; i < o.path.size(); ++i) {
      path.push_back(exact(o.path[i]));
      if (world.locate(path.back()) < 0)
        throw Error("path point " + std::to_string(i + 1) + " lies outside the polygon");
      if (i > 0 && !world.can_move(path[i - 1], path[i]))
        throw Error("path segment " + std::to_string(i) + "-" + std::to_string(i + 1) + " leaves the polygon");
    }
    x = path.front();
  } else {
    const int start = o.start_cell ? *o.start_cell : static_cast<int>(unit(rng) * strategy.size()) % strategy.size();
    if (start < 0 || start >= strategy.size()) throw Error("start cell out of range");
    const std::vector<Point> c = seek_candidates(strategy.cell(start));
    x = c.empty() ? strategy.cell(start).cell().ring.front() : c[static_cast<std::size_t>(unit(rng) * c.size()) % c.size()];
  }
  cell = strategy.locate(x);
  if (cell < 0) throw Error("the intruder's start lies outside the polygon");

  std::vector<RoadmapPosition> guards = strategy.targets(x, cell);
  // Patrols: the parameter t of a + t (b - a), exact; the target is the intruder's projection on
  // ab (clamped), which moves no faster than the intruder.
  const auto& patrols = strategy.patrols();
  const auto patrol_target = [&](std::size_t k) {
    const Point &a = patrols[k][0], &b = patrols[k][1];
    const Rational ux = b.x - a.x, uy = b.y - a.y;
    Rational t = ((x.x - a.x) * ux + (x.y - a.y) * uy) / (ux * ux + uy * uy);
    if (t < 0) t = 0;
    if (t > 1) t = 1;
    return t;
  };
  const auto patrol_point = [&](std::size_t k, const Rational& t) {
    const Point &a = patrols[k][0], &b = patrols[k][1];
    return Point(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
  };
  std::vector<Rational> patrol_at;  // set where the intruder starts (below)
  std::map<int, std::vector<Point>> candidates;                        // shadow-seeker, per cell
  std::map<int, std::unique_ptr<roadmap::PieceGeodesics>> geodesics;  // shadow-seeker, per cell
  double heading = 2 * kPi * unit(rng);
  const BoundaryWalk walk(strategy.polygon());
  double arc = 0;
  if (o.model == IntruderModel::kWallHugger) {
    x = walk.at(0);
    cell = strategy.locate(x);
    guards = strategy.targets(x, cell);
  }
  for (std::size_t k = 0; k < patrols.size(); ++k) patrol_at.push_back(patrol_target(k));
  std::size_t path_leg = 1;
  std::optional<Point> seek_target;  // shadow-seeker: where it is heading
  int seek_cell = -1;

  SimulationResult result;
  const int keep_every = std::max(1, o.steps / std::max(1, o.frames));
  auto frame = [&](double t, bool seen, bool own) {
    Frame f;
    f.time = t;
    f.intruder = to_double(x);
    f.in_sight = seen;
    f.own_guard = own;
    for (int i = 0; i < strategy.size(); ++i) f.guards.push_back(strategy.cell(i).point_at_d(guards[i]));
    result.frames.push_back(std::move(f));
  };
  frame(0, true, true);

  // One drifting step of length `step`; at a wall, a new random heading, up to `attempts` tries
  // (staying put if none gets through).
  const auto wander = [&](int attempts) {
    heading += turn(rng);
    for (int attempt = 0; attempt < attempts; ++attempt) {
      const PointD xd = to_double(x);
      const Point p = exact({xd.x + step * std::cos(heading), xd.y + step * std::sin(heading)});
      if (world.can_move(x, p)) return p;
      heading = 2 * kPi * unit(rng);
    }
    return x;
  };

  for (int s = 1; s <= o.steps; ++s) {
    if (s % 64 == 0) check_stop();
    // 1. The intruder moves.
    Point next = x;
    switch (o.model) {
      case IntruderModel::kRandomWalk:
        next = wander(24);
        break;
      case IntruderModel::kShadowSeeker: {
        const CellStrategy& cs = strategy.cell(cell);
        auto& cand = candidates[cell];
        if (cand.empty()) cand = seek_candidates(cs);
        const Point g = cs.point_at(guards[cell]);
        const PointD gd = to_double(g), xd = to_double(x);
        // Keep heading for the current target while it is still hidden from the guard (and in
        // this cell); otherwise pick the nearest hidden candidate. Committing avoids chattering
        // between two targets on either side of a line.
        const bool keep = seek_target && seek_cell == cell && *seek_target != x &&
                          !cs.ring().contains_segment(*seek_target, to_double(*seek_target), g, gd);
        if (!keep) {
          seek_target.reset();
          double best = 1e300;
          for (const Point& p : cand) {
            const PointD pd = to_double(p);
            const double d = distance(pd, xd);
            if (d < best && !cs.ring().contains_segment(p, pd, g, gd)) {
              best = d;
              seek_target = p;
            }
          }
          seek_cell = cell;
        }
        const Point* target = seek_target ? &*seek_target : nullptr;
        if (!target) {  // the guard sees all of this cell: wander
          next = wander(1);
          break;
        }
        auto& geo = geodesics[cell];
        if (!geo) geo = std::make_unique<roadmap::PieceGeodesics>(cs.cell().ring);
        const Path route = geo->shortest_path(x, *target);
        const Point& via = route.points.size() >= 2 ? route.points[1] : *target;
        const Point p = toward(x, via, step);
        if (world.can_move(x, p)) next = p;
        break;
      }
      case IntruderModel::kWallHugger:
        arc += step;
        next = walk.at(arc);
        break;
      case IntruderModel::kPath: {
        double left = step;
        Point p = x;
        while (left > 0 && path_leg < path.size()) {
          const double d = distance(to_double(p), to_double(path[path_leg]));
          if (d <= left) {
            left -= d;
            p = path[path_leg++];
          } else {
            p = toward(p, path[path_leg], left);
            if (!world.can_move(x, p)) p = path[path_leg - 1];  // rounding off a wall: stay on the corner
            left = 0;
          }
        }
        next = p;
        break;
      }
    }
    x = next;
    cell = strategy.locate(x, cell);
    if (cell < 0) throw Error("internal: the intruder left the polygon");
    // 2. The guards move toward their targets, at most their capped speed.
    const std::vector<RoadmapPosition> targets = strategy.targets(x, cell);
    for (int i = 0; i < strategy.size(); ++i) {
      const double speed = o.speed_factor * strategy.cell(i).cell().speed_ratio * evader_speed * (1 + 1e-9);
      guards[i] = strategy.cell(i).advance(guards[i], targets[i], speed * dt);
    }
    for (std::size_t k = 0; k < patrols.size(); ++k) {
      const Rational target = patrol_target(k);
      const double length = distance(to_double(patrols[k][0]), to_double(patrols[k][1]));
      const double reach = o.speed_factor * evader_speed * (1 + 1e-9) * dt / length;  // in t
      const double gap = Rational(target - patrol_at[k]).get_d();
      if (std::fabs(gap) <= reach) patrol_at[k] = target;
      else patrol_at[k] += Rational(gap > 0 ? reach : -reach);
    }
    // 3. In sight? In a cell the static cover holds, the plan's promise is that some cover guard
    // sees the intruder (that guard is "its own"); elsewhere the cell's guard does.
    const CellStrategy& own = strategy.cell(cell);
    const PointD xd = to_double(x);
    Point g = own.point_at(guards[cell]);
    bool own_sees = false;
    if (strategy.held(cell)) {
      const std::vector<Point>& cover = strategy.cover_guards();
      double nearest = std::numeric_limits<double>::infinity();
      for (const Point& c : cover) {
        const PointD cd = to_double(c);
        if (world.sees(x, xd, c, cd)) {
          own_sees = true;
          g = c;
          break;
        }
        const double d = std::hypot(cd.x - xd.x, cd.y - xd.y);
        if (d < nearest) nearest = d, g = c;  // reported as its guard when none sees it
      }
      for (std::size_t k = 0; k < patrols.size() && !own_sees; ++k) {
        const Point p = patrol_point(k, patrol_at[k]);
        if (world.sees(x, xd, p, to_double(p))) own_sees = true, g = p;
      }
    } else {
      own_sees = own.ring().contains_segment(x, xd, g, to_double(g));
    }
    bool seen = own_sees;
    for (int i = 0; i < strategy.size() && !seen; ++i) {
      if (strategy.held(i)) continue;  // not a guard of this plan
      const Point gi = strategy.cell(i).point_at(guards[i]);
      seen = world.sees(x, xd, gi, to_double(gi));
    }
    for (std::size_t i = 0; i < strategy.cover_guards().size() && !seen; ++i)
      seen = world.sees(x, xd, strategy.cover_guards()[i], to_double(strategy.cover_guards()[i]));
    ++result.steps;
    result.steps_in_sight += seen;
    result.steps_own_guard += own_sees;
    if (!own_sees && !result.first_own_loss)
      result.first_own_loss = SightLoss{s, s * dt, xd, cell, own.cell().piece, to_double(g)};
    if (!seen && !result.first_loss)
      result.first_loss = SightLoss{s, s * dt, xd, cell, own.cell().piece, to_double(g)};
    if (s % keep_every == 0) frame(s * dt, seen, own_sees);
    if (o.model == IntruderModel::kPath && path_leg >= path.size()) break;
  }
  result.duration = result.steps * dt;
  return result;
}

SweepResult sweep_cell(const PolygonStrategy& strategy, double evader_speed, int cell, SimulationOptions options) {
  SweepResult out;
  out.cell = cell;
  options.start_cell = cell;
  options.frames = 1;
  if (!(options.step_length > 0)) {
    const BoxD b = bounding_box(strategy.cell(cell).cell().ring);
    options.step_length = std::hypot(b.x1 - b.x0, b.y1 - b.y0) / 200;
  }
  for (int f = 20; f >= 1; --f) {
    options.speed_factor = f / 20.0;
    const SimulationResult r = simulate(strategy, evader_speed, options);
    if (f == 20) out.tracked_at_one = r.steps ? static_cast<double>(r.steps_own_guard) / r.steps : 1.0;
    if (r.first_own_loss) {
      out.breaks_at = options.speed_factor;
      out.first_loss_time = r.first_own_loss->time;
      break;
    }
  }
  return out;
}

}  // namespace guardspeed
