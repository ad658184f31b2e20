#include "merge/merge_cells.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <unordered_map>
#include <mutex>
#include <numeric>
#include <thread>
#include <tuple>

#include "error.h"
#include "geometry/exact_geometry.h"
#include "geometry/star_region.h"
#include "parallel_for.h"
#include "strategy/plan_guards.h"
#include "strategy/prove_strategy.h"
#include "strategy/replan.h"
#include "strategy/strategy.h"
#include "strategy/plan_mobile_guard.h"

namespace guardspeed {

MergeMethod parse_merge_method(const std::string& name) {
  if (name == "none") return MergeMethod::kNone;
  if (name == "greedy") return MergeMethod::kGreedy;
  if (name == "optimal") return MergeMethod::kOptimal;
  if (name == "exhaustive") return MergeMethod::kExhaustive;
  throw Error("unknown merge method '" + name + "' (none, greedy, optimal, exhaustive)");
}

std::string merge_method_name(MergeMethod method) {
  switch (method) {
    case MergeMethod::kNone: return "none";
    case MergeMethod::kGreedy: return "greedy";
    case MergeMethod::kOptimal: return "optimal";
    case MergeMethod::kExhaustive: return "exhaustive";
  }
  return "?";
}

std::vector<int> union_cycle(const Partition& partition, const std::vector<int>& ids) {
  // The union's boundary: every directed edge of its pieces whose reverse is not also there,
  // chained from each edge's end to the boundary edge that starts there.
  std::vector<std::pair<int, int>> edges;
  for (int id : ids) {
    const std::vector<int>& v = partition.pieces[id].vertices;
    for (std::size_t e = 0; e < v.size(); ++e) edges.emplace_back(v[e], v[(e + 1) % v.size()]);
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<int, int>> next;  // boundary edges, sorted by their start
  for (const auto& [a, b] : edges)
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(b, a))) {
      if (!next.empty() && next.back().first == a) return {};  // a vertex with two ways out
      next.emplace_back(a, b);
    }
  if (next.empty()) return {};
  const auto after = [&next](int v) {  // the end of the boundary edge out of v, or -1
    const auto it = std::lower_bound(next.begin(), next.end(), std::make_pair(v, -1));
    return it != next.end() && it->first == v ? it->second : -1;
  };
  std::vector<int> cycle{next.front().first};
  while (true) {
    const int w = after(cycle.back());
    if (w < 0) return {};
    if (w == cycle.front()) break;
    cycle.push_back(w);
    if (cycle.size() > next.size()) return {};
  }
  if (cycle.size() != next.size()) return {};  // more than one boundary: not connected
  return cycle;
}

std::optional<Point> kernel_point_fast(const std::vector<Point>& points, const std::vector<int>& cycle) {
  std::vector<PointD> doubles(points.size());
  for (int i : cycle) doubles[i] = frame_double(points[i], points[cycle[0]]);
  return kernel_point_fast(points, doubles, points[cycle[0]], cycle);
}

std::optional<Point> kernel_point_fast(const std::vector<Point>& points, const std::vector<PointD>& doubles,
                                       const Point& origin, const std::vector<int>& cycle) {
  // Clip a box by every edge's inner half-plane in floating point (in a frame at the first
  // vertex), take the centroid of what is left, and prove it exactly.
  const int m = static_cast<int>(cycle.size());
  const PointD od = doubles[cycle[0]];
  std::vector<PointD> v(m);
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  for (int i = 0; i < m; ++i) {
    v[i] = {doubles[cycle[i]].x - od.x, doubles[cycle[i]].y - od.y};
    x0 = std::min(x0, v[i].x), y0 = std::min(y0, v[i].y), x1 = std::max(x1, v[i].x), y1 = std::max(y1, v[i].y);
  }
  std::vector<PointD> poly{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, next;
  poly.reserve(m + 4);
  next.reserve(m + 4);
  for (int i = 0; i < m && poly.size() >= 3; ++i) {
    const PointD a = v[i], b = v[(i + 1) % m];
    const auto side = [&](const PointD& p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); };
    next.clear();
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const PointD &p = poly[k], &q = poly[(k + 1) % poly.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0) next.push_back(p);
      if ((sp >= 0) != (sq >= 0)) {
        const double t = sp / (sp - sq);
        next.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
      }
    }
    poly.swap(next);
  }
  if (poly.size() < 3) return std::nullopt;
  double area = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const PointD &p = poly[k], &q = poly[(k + 1) % poly.size()];
    const double w = p.x * q.y - q.x * p.y;
    area += w, cx += (p.x + q.x) * w, cy += (p.y + q.y) * w;
  }
  if (!(std::fabs(area) > 1e-18 * (x1 - x0) * (y1 - y0))) return std::nullopt;
  const Point& o = points[cycle[0]];
  const Point c{o.x + Rational(cx / (3 * area)), o.y + Rational(cy / (3 * area))};
  const PointD cd = frame_double(c, origin);
  for (int i = 0; i < m; ++i) {
    const int a = cycle[i], b = cycle[(i + 1) % m];
    if (orientation(points[a], doubles[a], points[b], doubles[b], c, cd) < 0) return std::nullopt;
  }
  return c;
}

namespace {

/// A cell's proof on the heap: the memo holds an Option per set of pieces tried (10^6 and more
/// on a large plan), most of them with no proof to keep, so 8 bytes each instead of 256.
class BoxedCheck {
 public:
  BoxedCheck() = default;
  BoxedCheck(const BoxedCheck& o) : p_(o.p_ ? std::make_unique<CellCheck>(*o.p_) : nullptr) {}
  BoxedCheck(BoxedCheck&&) = default;
  BoxedCheck& operator=(const BoxedCheck& o) {
    p_ = o.p_ ? std::make_unique<CellCheck>(*o.p_) : nullptr;
    return *this;
  }
  BoxedCheck& operator=(BoxedCheck&&) = default;
  BoxedCheck& operator=(CellCheck c) {
    p_ = std::make_unique<CellCheck>(std::move(c));
    return *this;
  }
  const CellCheck& get() const {
    static const CellCheck none;
    return p_ ? *p_ : none;
  }
  operator const CellCheck&() const { return get(); }
  bool ok() const { return get().ok(); }
  void reset() { p_.reset(); }

 private:
  std::unique_ptr<CellCheck> p_;
};

/// What one cell of the plan would be: its guards (as guard cells), their number, its speed.
struct Option {
  bool feasible = false;
  std::vector<int> pieces;
  std::vector<int> vertices;
  std::vector<GuardCell> guards;
  int count = 0;
  double ratio = 0;
  BoxedCheck check;
  bool mobile_tried = false;
  std::unique_ptr<GuardCell> refine;  ///< a mobile cell kept at the cap's radii, to tighten if kept
  /// Intruder positions its guard missed at larger zone scales: each is tried (cheaply, exactly)
  /// at a new scale before a whole proof, and refutes it when the guard misses it there too.
  std::vector<Point> witnesses;
  bool counted = false;           ///< asked for by a plain (not speculative) call: in the counts
  bool mobile_uncounted = false;  ///< a mobile guard tried, not yet in the counts
  std::exception_ptr error;       ///< what a speculative call met, raised when the set is asked for
};

class Merger {
 public:
  Merger(const Report& r, const SolveOptions& o, double cap) : r_(r), o_(o), cap_(cap), n_(r.polygon.size()) {
    // Every vertex's doubles in one frame at the first vertex: translation and scale change
    // nothing in the kernel search.
    doubles_.reserve(r.polygon.vertices.size());
    for (const Point& p : r.polygon.vertices) doubles_.push_back(frame_double(p, r.polygon.vertices[0]));
    const int k = static_cast<int>(r.partition.pieces.size());
    adjacent_.resize(k);
    std::map<std::pair<int, int>, int> owner;
    for (int p = 0; p < k; ++p) {
      const std::vector<int>& v = r.partition.pieces[p].vertices;
      for (std::size_t e = 0; e < v.size(); ++e) owner[{v[e], v[(e + 1) % v.size()]}] = p;
    }
    for (const auto& [edge, p] : owner) {
      const auto it = owner.find({edge.second, edge.first});
      if (it != owner.end() && it->second != p) adjacent_[p].push_back(it->second);
    }
    // Each piece edge's twin: the piece holding the reverse edge, and its index there.
    across_.resize(k);
    for (int p = 0; p < k; ++p) {
      const std::vector<int>& v = r.partition.pieces[p].vertices;
      across_[p].assign(v.size(), {-1, -1});
      for (std::size_t e = 0; e < v.size(); ++e) {
        const auto it = owner.find({v[(e + 1) % v.size()], v[e]});
        if (it == owner.end()) continue;
        const std::vector<int>& w = r.partition.pieces[it->second].vertices;
        const int f = static_cast<int>(std::find(w.begin(), w.end(), v[(e + 1) % v.size()]) - w.begin());
        across_[p][e] = {it->second, f};
      }
    }

    for (auto& a : adjacent_) {
      std::sort(a.begin(), a.end());
      a.erase(std::unique(a.begin(), a.end()), a.end());
    }
  }

  int pieces() const { return static_cast<int>(adjacent_.size()); }
  const std::vector<int>& adjacent(int p) const { return adjacent_[p]; }

  /// The cell made of `ids` (sorted), memoised; with `mobile` false a union is tried with a
  /// static guard only (cheap), and may be tried with a mobile one later.
  ///
  /// Safe to call from several threads on disjoint sets of pieces: the memo's structure is
  /// guarded, and an entry is only ever filled in by one thread at a time. A `speculative` call
  /// forms the cell ahead of need on an idle core (see optimal): it is not counted, and any
  /// error it met is raised, only when a plain call asks for the set, so the plan, the counts
  /// and the errors are those of forming cells one by one.
  const Option& option(const std::vector<int>& ids, bool mobile = true, bool speculative = false) {
    check_stop();
    Option* entry = nullptr;
    {
      Shard& shard = shard_of(ids);
      const std::lock_guard<std::mutex> lock(shard.mutex);
      const auto it = shard.map.find(ids);
      if (it != shard.map.end()) entry = &it->second;
    }
    if (!entry) {
      Option o;
      try {
        o = ids.size() == 1 ? single(ids[0]) : merged_static(ids);
      } catch (...) {
        if (!speculative) throw;
        o = Option{};
        o.mobile_tried = true;
        o.error = std::current_exception();
      }
      o.pieces = ids;
      Shard& shard = shard_of(ids);
      const std::lock_guard<std::mutex> lock(shard.mutex);
      entry = &shard.map.emplace(ids, std::move(o)).first->second;  // node-based: entries never move
    }
    Option& o = *entry;
    if (mobile && !o.feasible && !o.mobile_tried && ids.size() > 1) {
      o.mobile_tried = true;
      o.mobile_uncounted = true;
      try {
        merged_mobile(o);
      } catch (...) {
        if (!speculative) throw;
        o.error = std::current_exception();
      }
    }
    // A set no guard can hold keeps its verdict only: nothing reads its ring or checks again.
    if (!o.feasible && !o.error && (o.mobile_tried || ids.size() == 1 || !mobile_allowed(ids))) forget(o);
    if (!speculative) {
      if (o.error) std::rethrow_exception(o.error);
      if (!o.counted) {
        o.counted = true;
        ++tested_;
      }
      if (o.mobile_uncounted) {
        o.mobile_uncounted = false;
        ++mobile_tried_;
      }
    }
    return o;
  }

  /// Whether candidate cells may be formed on several threads: every stage they use is
  /// re-entrant, except the Ipopt and NLopt solvers, which then run on one thread.
  bool parallel() const { return o_.solver == solvers::SolverKind::kClosedForm; }
  int threads() const { return worker_threads(o_); }

  /// The memoised cell of `ids`, to tighten in place (it must have been formed).
  Option& option_for_update(const std::vector<int>& ids) {
    option(ids);
    Shard& shard = shard_of(ids);
    const std::lock_guard<std::mutex> lock(shard.mutex);
    return shard.map.find(ids)->second;
  }

  /// The memo's entry of `ids`, formed already (by a plain or speculative call), to tighten in
  /// place without counting it again.
  Option& entry(const std::vector<int>& ids) {
    Shard& shard = shard_of(ids);
    const std::lock_guard<std::mutex> lock(shard.mutex);
    return shard.map.at(ids);
  }

  /// After the optimal merge has settled a piece: a set with that piece on top that it did not
  /// choose is never asked for again (every set has one top piece, and only the chosen set of
  /// each piece makes the plan), so it leaves the memo, which then holds about one set per
  /// piece instead of every set tried. Not when every cell is wanted afterwards (keep_all:
  /// mixed plans' candidates).
  void release(const std::vector<int>& ids) {
    if (keep_all_) return;
    Shard& shard = shard_of(ids);
    const std::lock_guard<std::mutex> lock(shard.mutex);
    const auto it = shard.map.find(ids);
    if (it != shard.map.end() && !it->second.error) shard.map.erase(it);
  }
  void keep_all(bool keep) { keep_all_ = keep; }

  /// Whether a mobile guard could be tried on `ids` at all (size, cap, and no piece on a loop
  /// round a hole: those keep static guards).
  bool mobile_allowed(const std::vector<int>& ids) const {
    if (!(o_.merge_mobile && ids.size() > 1 && static_cast<int>(ids.size()) <= o_.merge_mobile_group && cap_ > 0))
      return false;
    return std::none_of(ids.begin(), ids.end(), [this](int p) { return on_loop(p); });
  }
  bool on_loop(int p) const { return !r_.loop_pieces.empty() && r_.loop_pieces[p]; }
  long mobile_tried() const { return mobile_tried_; }

  long tested() const { return tested_; }

  /// Cores with nothing to do while the optimal merge works on several threads (each may form
  /// a candidate cell ahead of need); 0 on one thread.
  int idle_workers() const { return std::max(0, workers_ - busy_.load()); }
  void set_workers(int workers) { workers_ = workers; }
  void piece_started() { ++busy_; }
  void piece_done() { --busy_; }
  /// Whether the cell of `ids` is formed already, its mobile guard tried (or not needed).
  bool formed(const std::vector<int>& ids) const {
    Shard& shard = shard_of(ids);
    const std::lock_guard<std::mutex> lock(shard.mutex);
    const auto it = shard.map.find(ids);
    return it != shard.map.end() && (it->second.mobile_tried || it->second.feasible);
  }

 private:
  const Report& r_;
  const SolveOptions& o_;
  double cap_;
  int n_;
  std::vector<std::vector<int>> adjacent_;
  std::vector<std::vector<std::pair<int, int>>> across_;  // per piece edge: (piece, edge) of its twin, or -1
  std::vector<PointD> doubles_;  // of the polygon's vertices
  /// Sets of pieces (sorted ids) hashed: a lookup costs O(set size), not a tree's log of the
  /// candidates times a comparison of vectors (the largest own cost in a profile at 10^5).
  struct IdsHash {
    std::size_t operator()(const std::vector<int>& ids) const {
      std::size_t h = 0xcbf29ce484222325ull;
      for (int id : ids) h = (h ^ static_cast<std::size_t>(id)) * 0x100000001b3ull;
      return h;
    }
  };
  /// The memo in shards by hash, each with its own lock: workers forming cells at once rarely
  /// wait for each other (one lock for all was a tenth of a merge on two threads).
  struct Shard {
    std::unordered_map<std::vector<int>, Option, IdsHash> map;
    std::mutex mutex;
  };
  static constexpr std::size_t kShards = 64;
  mutable std::array<Shard, kShards> memo_;
  Shard& shard_of(const std::vector<int>& ids) const { return memo_[(IdsHash{}(ids) >> 7) % kShards]; }
  std::atomic<long> mobile_tried_{0};
  std::atomic<long> tested_{0};
  int workers_ = 0;  // of the optimal merge, when on several threads
  bool keep_all_ = false;
  std::atomic<int> busy_{0};

  /// Frees what an infeasible set holds beyond its verdict (most of the memo at 10^5 pieces).
  static void forget(Option& o) {
    if (o.vertices.capacity() == 0 && o.guards.empty() && o.witnesses.empty()) return;
    std::vector<int>().swap(o.vertices);
    std::vector<GuardCell>().swap(o.guards);
    std::vector<Point>().swap(o.witnesses);
    o.check.reset();
    o.refine.reset();
  }

  /// A piece on its own: its proved plan, or (its speed above the cap) static guards on parts.
  Option single(int k) {
    Option o;
    o.vertices = r_.partition.pieces[k].vertices;
    o.guards = piece_guard_cells(r_, k);
    o.count = static_cast<int>(o.guards.size());
    o.ratio = piece_speed_ratio(r_.mobile[k]);
    o.check = k < static_cast<int>(r_.verification.size()) ? r_.verification[k].check : CellCheck{};
    o.feasible = true;
    if (o.ratio <= cap_) return o;
    // Above the cap: static guards on the fewest kernel-holding parts cut along diagonals.
    std::vector<std::vector<int>> parts;
    std::vector<Diagonal> cuts;
    static_parts(r_.polygon.vertices, o.vertices,
                 [this](const std::vector<int>& c) { return kernel_point_of(c).has_value(); }, parts, cuts);
    o.guards.clear();
    CellCheck total;
    for (const std::vector<int>& part : parts) {
      const std::optional<Point> at = kernel_point_of(part);
      GuardCell c = static_guard_cell(r_.polygon.vertices, k, static_cast<int>(o.guards.size()), part, *at);
      accumulate(total, verify_cell(CellStrategy(c), o_.verify_options));
      o.guards.push_back(std::move(c));
    }
    o.count = static_cast<int>(o.guards.size());
    o.ratio = 0;
    o.check = total;
    return o;
  }

  std::optional<Point> kernel_point_of(const std::vector<int>& cycle) const {
    if (auto p = kernel_point_fast(r_.polygon.vertices, doubles_, r_.polygon.vertices[0], cycle)) return p;
    return analyse_piece(r_.polygon.vertices, cycle).kernel_point;
  }

  /// union_cycle(partition, ids), the same cycle, by walking the union's boundary with the
  /// twins of the piece edges (no sorting): from the boundary edge of smallest start vertex,
  /// each next boundary edge is the one after the last, turning through the pieces of `ids`
  /// round their common vertex. Empty where union_cycle is: several boundaries, or a vertex
  /// passed twice.
  std::vector<int> union_of(const std::vector<int>& ids) {
    const auto inside = [&ids](int q) { return q >= 0 && std::binary_search(ids.begin(), ids.end(), q); };
    const auto& pieces = r_.partition.pieces;
    int bp = -1, be = -1, count = 0;
    for (int p : ids) {
      const std::vector<int>& v = pieces[p].vertices;
      for (std::size_t e = 0; e < v.size(); ++e)
        if (!inside(across_[p][e].first)) {
          ++count;
          if (bp < 0 || v[e] < pieces[bp].vertices[be]) bp = p, be = static_cast<int>(e);
        }
    }
    if (bp < 0) return {};
    std::vector<int> cycle;
    cycle.reserve(count);
    thread_local std::vector<char> seen;  // per polygon vertex; all 0 between calls
    if (seen.size() < r_.polygon.vertices.size()) seen.assign(r_.polygon.vertices.size(), 0);
    bool repeated = false;
    for (int p = bp, e = be;;) {
      const int v = pieces[p].vertices[e];
      if (seen[v]) {
        repeated = true;
        break;
      }
      seen[v] = 1;
      cycle.push_back(v);
      if (static_cast<int>(cycle.size()) > count) break;
      e = (e + 1) % static_cast<int>(pieces[p].vertices.size());
      while (inside(across_[p][e].first)) {
        const auto [q, f] = across_[p][e];
        p = q;
        e = (f + 1) % static_cast<int>(pieces[p].vertices.size());
      }
      if (p == bp && e == be) break;
    }
    for (int v : cycle) seen[v] = 0;
    if (repeated || static_cast<int>(cycle.size()) != count) return {};
    return cycle;
  }

  /// A union of two or more pieces with one static guard, where its kernel is found fast.
  Option merged_static(const std::vector<int>& ids) {
    Option o;
    o.vertices = union_of(ids);
    if (!o.vertices.empty() && r_.cut && passes_a_point_twice(o.vertices, r_.cut->origin)) o.vertices.clear();  // round a hole
    if (o.vertices.empty()) {
      o.mobile_tried = true;  // not a cell at all
      return o;
    }
    if (const std::optional<Point> at = kernel_point_fast(r_.polygon.vertices, doubles_, r_.polygon.vertices[0], o.vertices))
      set_static(o, ids, *at);
    return o;
  }

  void set_static(Option& o, const std::vector<int>& ids, const Point& at) const {
    GuardCell c = static_guard_cell(r_.polygon.vertices, ids[0], 0, o.vertices, at);
    o.check = verify_cell(CellStrategy(c), o_.verify_options);
    if (!o.check.ok()) return;
    o.guards.assign(1, std::move(c));
    o.count = 1;
    o.ratio = 0;
    o.feasible = true;
  }

  /// c with its radii times s; `bounds` is a strategy of c at any radii (its spokes' exact
  /// lengths give the speed).
  static GuardCell scaled(const GuardCell& c, double s, const CellStrategy& bounds) {
    GuardCell d = c;
    for (double& rr : d.radii) rr *= s;
    d.speed_ratio = bounds.proved_speed_ratio(d.radii);
    return d;
  }

  /// c with its radii shrunk as far as `cap` allows: scaled by about c.speed_ratio / cap, and a
  /// few ulps more where the rounded-up speed would land just above the cap.
  static std::pair<GuardCell, double> at_cap(const GuardCell& c, double cap, const CellStrategy& bounds) {
    double s = c.speed_ratio / cap;
    GuardCell d = scaled(c, s, bounds);
    for (int k = 0; k < 16 && d.speed_ratio > cap; ++k) {
      s = std::nextafter(s, 2.0) * (1 + 0x1p-50);
      d = scaled(c, s, bounds);
    }
    return {std::move(d), s};
  }

  /// `strategy` (of cell c) with c's radii times s, as scaled(c, s) but rebuilding nothing.
  static void rescale(CellStrategy& strategy, const GuardCell& c, double s) {
    std::vector<double> radii = c.radii;
    for (double& rr : radii) rr *= s;
    strategy.set_radii(radii, strategy.proved_speed_ratio(radii));
  }

 public:
  /// A kept cell proved only at the smallest radii the cap allows: its largest proved zone scale,
  /// to within 2%. Between a proved scale lo and a refuted one hi, each step proves one scale:
  /// just below where the newest counterexample starts to refute (found by bisecting that one
  /// point's exact test, which is cheap, to 0.25%): 1% below at first, 2% after a failed proof
  /// (a pass there still ends the search); with no counterexample to follow, the geometric
  /// middle. A proof that fails gives the next counterexample; one that passes ends the search.
  /// (About two proofs per cell; a bisection of the whole interval needs four or five.)
  void refine(Option& o) const {
    if (!o.refine) return;
    const GuardCell& c = *o.refine;
    CellStrategy strategy(c);
    double lo = at_cap(c, cap_, strategy).second, hi = 1;  // lo proved, hi refuted
    int newest = o.witnesses.empty() ? -1 : static_cast<int>(o.witnesses.size()) - 1;
    int failed = 0;
    while (hi / lo > 1.02) {
      double s = std::sqrt(lo * hi);
      if (newest >= 0) {
        // Not refuting at lo (proved), refuting at hi: narrow to where it starts to refute.
        const Point& x = o.witnesses[newest];
        double a = lo;
        while (hi / a > 1.0025) {
          const double mid = std::sqrt(a * hi);
          rescale(strategy, c, mid);
          (refutes(strategy, x) ? hi : a) = mid;
        }
        if (hi / lo <= 1.02) break;
        s = std::max(s, hi / (failed == 0 ? 1.01 : 1.0199));
        newest = -1;
      }
      rescale(strategy, c, s);
      const auto refuting = std::find_if(o.witnesses.begin(), o.witnesses.end(),
                                         [&](const Point& x) { return refutes(strategy, x); });
      if (refuting != o.witnesses.end()) {
        hi = s;
        newest = static_cast<int>(refuting - o.witnesses.begin());
        continue;
      }
      CellCheck k = verify_cell(strategy, o_.verify_options);
      if (k.ok()) {
        lo = s;
        o.check = std::move(k);
      } else {
        hi = s;
        ++failed;
        const std::size_t before = o.witnesses.size();
        keep_witness(k, o.witnesses);
        if (o.witnesses.size() > before) newest = static_cast<int>(before);
      }
    }
    o.guards.assign(1, scaled(c, lo, strategy));
    o.ratio = o.guards[0].speed_ratio;
    o.refine.reset();
    o.witnesses.clear();
  }

  /// Whether x shows that `strategy` cannot be proved (exact): its guard misses x, or the map
  /// jumps at x.
  static bool refutes(const CellStrategy& strategy, const Point& x) {
    return guard_misses(strategy, x) || zones_meet_at(strategy, x);
  }

  /// Whether one of `witnesses` refutes `strategy` (exact: the proof would fail).
  static bool refuted(const CellStrategy& strategy, const std::vector<Point>& witnesses) {
    return std::any_of(witnesses.begin(), witnesses.end(), [&](const Point& x) { return refutes(strategy, x); });
  }

  /// Keeps the intruder position a failed proof found unseen, or where the map jumps.
  static void keep_witness(const CellCheck& k, std::vector<Point>& witnesses) {
    if ((k.reason == "visibility" || k.reason == "jump") && k.counterexample) witnesses.push_back(*k.counterexample);
  }

 private:
  /// The reflex corners of the sub-polygon `cycle` (counter-clockwise).
  int reflex_corners(const std::vector<int>& cycle) const {
    const std::vector<Point>& pts = r_.polygon.vertices;
    const int m = static_cast<int>(cycle.size());
    int count = 0;
    for (int i = 0; i < m; ++i) {
      const int a = cycle[(i + m - 1) % m], b = cycle[i], c = cycle[(i + 1) % m];
      count += orientation(pts[a], doubles_[a], pts[b], doubles_[b], pts[c], doubles_[c]) < 0;
    }
    return count;
  }

  /// A lower bound on the V_g*/V_e of any hub-and-spoke guard of a union with geometry g: for two
  /// reflex corners whose star regions are apart by D, either both get spokes, whose lengths add up
  /// to at least D against r_j + r_k <= |C_j - C_k|, or the hub sees round one and the other's
  /// spoke is at least D long against r <= |C_j - C_k|. So V >= D / |C_j - C_k|, and likewise
  /// V >= D / (c_j + c_k) with c the clearances. (Floating point, with a margin; it only decides
  /// which unions are not worth planning.)
  double speed_lower_bound(const PieceGeometry& g) const {
    const std::vector<Point>& pts = r_.polygon.vertices;
    std::vector<double> clearance(g.reflex.size(), 1e300);
    for (std::size_t a = 0; a < g.reflex.size(); ++a)
      for (std::size_t b = 0; b < g.reflex.size(); ++b)
        if (a != b) {
          const PointD ca = to_double(pts[g.reflex[a]]), cb = to_double(pts[g.reflex[b]]);
          clearance[a] = std::min(clearance[a], std::hypot(ca.x - cb.x, ca.y - cb.y));
        }
    double bound = 0;
    for (std::size_t a = 0; a < g.star_regions.size(); ++a)
      for (std::size_t b = a + 1; b < g.star_regions.size(); ++b) {
        const std::vector<PointD>& p = g.star_regions[a].boundary;
        const std::vector<PointD>& q = g.star_regions[b].boundary;
        double d = 1e300;
        for (std::size_t i = 0; i < p.size() && d > 0; ++i)
          for (std::size_t k = 0; k < q.size() && d > 0; ++k)
            d = std::min(d, segments_distance(p[i], p[(i + 1) % p.size()], q[k], q[(k + 1) % q.size()]));
        if (d > 0 && (inside(p, q[0]) || inside(q, p[0]))) d = 0;
        const PointD ca = to_double(pts[g.reflex[a]]), cb = to_double(pts[g.reflex[b]]);
        const double o = std::hypot(ca.x - cb.x, ca.y - cb.y);
        // Also r_j <= c_j, the distance from C_j to its nearest other reflex vertex: the two
        // spoke lengths (or the one) are at most V (c_a + c_b), so V >= D / (c_a + c_b).
        const double reach = std::min(o, clearance[a] + clearance[b]);
        if (reach > 0) bound = std::max(bound, d * (1 - 1e-9) / reach);
      }
    return bound;
  }

  static double segments_distance(const PointD& a, const PointD& b, const PointD& c, const PointD& d) {
    const auto o = [](const PointD& p, const PointD& q, const PointD& r) {
      return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    };
    const double o1 = o(a, b, c), o2 = o(a, b, d), o3 = o(c, d, a), o4 = o(c, d, b);
    if (((o1 >= 0) != (o2 >= 0)) && ((o3 >= 0) != (o4 >= 0))) return 0;
    return std::min({distance_to_segment(c, d, a), distance_to_segment(c, d, b), distance_to_segment(a, b, c),
                     distance_to_segment(a, b, d)});
  }

  static bool inside(const std::vector<PointD>& ring, const PointD& x) {
    bool in = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
      if ((ring[i].y > x.y) != (ring[j].y > x.y) &&
          x.x < (ring[j].x - ring[i].x) * (x.y - ring[i].y) / (ring[j].y - ring[i].y) + ring[i].x)
        in = !in;
    return in;
  }

  /// The same union with one mobile guard over its reflex vertices, proved at a speed within the
  /// cap (with smaller zones if needed), or a static one where exact analysis finds a kernel the
  /// floating-point clip missed.
  void merged_mobile(Option& o) const {
    const std::vector<int>& ids = o.pieces;
    if (!mobile_allowed(ids)) return;
    const std::vector<Point>& pts = r_.polygon.vertices;
    // A union of k pieces is tried with one mobile guard when it has at most k + 2 reflex
    // corners (and at most merge_max_reflex): the unions that save guards at a speed within the
    // cap, on the shared polygons, while the exact analysis of the others is skipped. Those
    // still get the exact kernel test, for a static guard the floating-point search missed.
    const int limit = std::min(o_.merge_max_reflex, static_cast<int>(ids.size()) + 2);
    if (reflex_corners(o.vertices) > limit) {
      if (has_kernel(pts, o.vertices))
        if (const std::optional<Point> at = analyse_piece(pts, o.vertices).kernel_point) set_static(o, ids, *at);
      return;
    }
    const AnalysedPiece analysed(pts, o.vertices);  // its star regions rendered exactly only if planned
    const PieceGeometry& g = analysed.geometry();
    if (!g.kernel_empty()) {
      set_static(o, ids, *g.kernel_point);
      return;
    }
    if (speed_lower_bound(g) > cap_ * (1 + 1e-9)) return;
    SolveOptions plain = o_;
    plain.ompl.reset();
    plain.joint = false;
    // A plan above the cap is abandoned as soon as that is certain (closed form: its score).
    const double give_up = plain.solver == solvers::SolverKind::kClosedForm ? cap_ : std::numeric_limits<double>::infinity();
    const std::vector<std::vector<Point>> stars = analysed.exact_star_regions();
    MobilePlan m = plan_mobile_guard(pts, o.vertices, g, plain, give_up, &stars);
    // A proof can only raise the speed. A plan above the cap by a rounding error (its claim is
    // rounded up from the exact spoke lengths) has its zones shrunk by as much to meet it.
    if (!(m.speed.ratio <= cap_ * (1 + 0x1p-40))) return;
    GuardCell c = mobile_guard_cell(pts, ids[0], o.vertices, m);
    CellStrategy strategy(c);
    if (c.speed_ratio > cap_) {
      c = at_cap(c, cap_, strategy).first;
      strategy.set_radii(c.radii, c.speed_ratio);
    }
    if (!(c.speed_ratio <= cap_)) return;
    CellCheck check = verify_cell(strategy, o_.verify_options);
    if (!check.ok()) {
      // The smallest radii the cap allows: if they are not proved, none is. If they are, the
      // cell is feasible at a speed within the cap; the largest proved scale is searched only
      // for the cells the merge keeps (refine).
      keep_witness(check, o.witnesses);
      GuardCell low = at_cap(c, cap_, strategy).first;
      strategy.set_radii(low.radii, low.speed_ratio);
      if (refuted(strategy, o.witnesses)) return;
      check = verify_cell(strategy, o_.verify_options);
      if (!check.ok()) return;
      o.refine = std::make_unique<GuardCell>(c);
      c = std::move(low);
    }
    o.check = std::move(check);
    o.ratio = c.speed_ratio;
    o.guards.assign(1, std::move(c));
    o.count = 1;
    o.feasible = true;
  }
};

/// Lexicographic cost of a plan: guards, then the largest speed ratio.
struct Cost {
  int guards = 0;
  double ratio = 0;
  bool operator<(const Cost& o) const { return guards != o.guards ? guards < o.guards : ratio < o.ratio; }
};

/// Cells of the greedy merge: each cell takes adjacent pieces while the union stays feasible and
/// the guard count falls, in piece order, until nothing changes.
std::vector<std::vector<int>> greedy(Merger& m) {
  const int k = m.pieces();
  std::vector<int> cell_of(k);
  std::iota(cell_of.begin(), cell_of.end(), 0);
  std::vector<std::vector<int>> cells(k);
  for (int p = 0; p < k; ++p) cells[p] = {p};
  for (bool changed = true; changed;) {
    changed = false;
    for (int c = 0; c < k; ++c) {
      if (cells[c].empty()) continue;
      for (bool grew = true; grew;) {
        grew = false;
        std::vector<int> near;
        for (int p : cells[c])
          for (int q : m.adjacent(p))
            if (cell_of[q] != c) near.push_back(cell_of[q]);
        std::sort(near.begin(), near.end());
        near.erase(std::unique(near.begin(), near.end()), near.end());
        for (int d : near) {
          std::vector<int> u = cells[c];
          u.insert(u.end(), cells[d].begin(), cells[d].end());
          std::sort(u.begin(), u.end());
          if (static_cast<int>(u.size()) > 64) continue;
          const Option& o = m.option(u);
          if (!o.feasible || o.count >= m.option(cells[c]).count + m.option(cells[d]).count) continue;
          for (int p : cells[d]) cell_of[p] = c;
          cells[c] = u;
          cells[d].clear();
          grew = changed = true;
          break;
        }
      }
    }
  }
  std::vector<std::vector<int>> out;
  for (auto& c : cells)
    if (!c.empty()) out.push_back(c);
  return out;
}

/// Fewest cells: root the piece tree; for every piece v, the best plan of its subtree is the
/// best over the connected sets S of at most `limit` pieces with v on top (S's guards plus the
/// best plans of the subtrees hanging off S).
std::vector<std::vector<int>> optimal(Merger& m, int limit) {
  const int k = m.pieces();
  std::vector<int> parent(k, -1), order;
  std::vector<std::vector<int>> children(k);
  std::vector<bool> seen(k, false);
  for (int root = 0; root < k; ++root) {  // a forest, in case
    if (seen[root]) continue;
    std::vector<int> stack{root};
    seen[root] = true;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      order.push_back(v);
      for (int u : m.adjacent(v))
        if (!seen[u]) {
          seen[u] = true;
          parent[u] = v;
          children[v].push_back(u);
          stack.push_back(u);
        }
    }
  }
  std::vector<Cost> best(k);
  std::vector<std::vector<int>> best_set(k), best_hanging(k);
  const auto solve = [&](int v) {
    // Every connected set S with v on top, of at most `limit` pieces, with the subtrees hanging
    // off it: each frontier piece is in S, or hangs off it.
    std::vector<std::pair<std::vector<int>, std::vector<int>>> sets;
    std::vector<int> set{v}, hanging;
    // Each call leaves `frontier` as it found it (no copies of it are made).
    const auto grow = [&](const auto& self, std::vector<int>& frontier) -> void {
      if (frontier.empty() || static_cast<int>(set.size()) == limit) {
        std::vector<int> ids = set, h = hanging;
        std::sort(ids.begin(), ids.end());
        h.insert(h.end(), frontier.begin(), frontier.end());
        sets.emplace_back(std::move(ids), std::move(h));
        return;
      }
      const int c = frontier.back();
      frontier.pop_back();
      hanging.push_back(c);
      self(self, frontier);
      hanging.pop_back();
      set.push_back(c);
      const std::size_t size = frontier.size();
      frontier.insert(frontier.end(), children[c].begin(), children[c].end());
      self(self, frontier);
      frontier.resize(size);
      set.pop_back();
      frontier.push_back(c);
    };
    std::vector<int> frontier = children[v];
    grow(grow, frontier);
    bool have = false;
    const auto consider = [&](const std::pair<std::vector<int>, std::vector<int>>& sh, const Option& o) {
      if (!o.feasible) return;
      Cost c{o.count, o.ratio};
      for (int h : sh.second) c = Cost{c.guards + best[h].guards, std::max(c.ratio, best[h].ratio)};
      if (!have || c < best[v]) {
        have = true;
        best[v] = c;
        best_set[v] = sh.first;
        best_hanging[v] = sh.second;
      }
    };
    // Static guards first (cheap), cheapest first: a union of two or more pieces with a static
    // guard costs exactly one guard at speed 0 plus its hanging subtrees' plans, so one that could
    // not beat the best so far is never formed. Then a mobile guard only where it could save a
    // guard.
    std::vector<std::pair<Cost, std::size_t>> fixed;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      if (sets[i].first.size() == 1) {
        consider(sets[i], m.option(sets[i].first, false));  // v alone: always a plan
        continue;
      }
      Cost c{1, 0};
      for (int h : sets[i].second) c = Cost{c.guards + best[h].guards, std::max(c.ratio, best[h].ratio)};
      fixed.emplace_back(c, i);
    }
    std::stable_sort(fixed.begin(), fixed.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [bound, i] : fixed) {
      if (have && !(bound < best[v])) break;
      consider(sets[i], m.option(sets[i].first, false));
    }
    // A merged mobile cell costs exactly one guard plus its hanging subtrees' plans, so trying the
    // candidates cheapest first, the first feasible one is the best: no later one can save more.
    std::vector<std::pair<int, std::size_t>> mobile;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      if (!m.mobile_allowed(sets[i].first)) continue;
      int bound = 1;
      for (int h : sets[i].second) bound += best[h].guards;
      mobile.emplace_back(bound, i);
    }
    std::stable_sort(mobile.begin(), mobile.end());
    for (std::size_t at = 0; at < mobile.size(); ++at) {
      const auto [bound, i] = mobile[at];
      if (have && bound >= best[v].guards) break;
      // Cores left idle (few pieces ready) form the next candidates the bound still admits
      // meanwhile; each is taken up (or left unused) in order, as if formed one by one.
      std::vector<std::thread> ahead;
      for (std::size_t h = at + 1; h < mobile.size() && static_cast<int>(ahead.size()) < m.idle_workers(); ++h) {
        if (have && mobile[h].first >= best[v].guards) break;
        if (m.formed(sets[mobile[h].second].first)) continue;
        ahead.emplace_back([&m, &ids = sets[mobile[h].second].first, stop = current_stop()] {
          const StopScope scope(stop);
          try {
            m.option(ids, true, true);
          } catch (...) {  // (the set is formed again, by the plain call, if it is reached)
          }
        });
      }
      const Option& o = m.option(sets[i].first, true);
      for (std::thread& t : ahead) t.join();
      consider(sets[i], o);
    }
    for (const auto& sh : sets)
      if (sh.first != best_set[v]) m.release(sh.first);
  };
  // Children before parents. On several threads: a piece is ready once all its children are
  // done, and each worker takes the next ready piece. Two pieces in progress at once are never
  // one above the other, so their sets of pieces are disjoint (the memo's entries too), and each
  // piece's result depends on its subtree alone: the plan is the same on any number of threads.
  const int workers = m.parallel() && k >= 16 ? m.threads() : 1;
  if (workers == 1) {
    for (auto it = order.rbegin(); it != order.rend(); ++it) solve(*it);
  } else {
    std::vector<int> waiting(k);  // children not yet done
    std::vector<int> ready;
    for (int v = 0; v < k; ++v) {
      waiting[v] = static_cast<int>(children[v].size());
      if (waiting[v] == 0) ready.push_back(v);
    }
    std::reverse(ready.begin(), ready.end());  // take the lowest-numbered leaves first
    std::mutex mutex;
    std::condition_variable wake;
    int done = 0, busy = 0;
    std::exception_ptr failure;
    const StopToken* stop = current_stop();
    const auto work = [&] {
      const StopScope scope(stop);
      std::unique_lock<std::mutex> lock(mutex);
      while (true) {
        wake.wait(lock, [&] { return !ready.empty() || done == k || failure || busy == 0; });
        if (done == k || failure || ready.empty()) break;
        const int v = ready.back();
        ready.pop_back();
        ++busy;
        m.piece_started();
        lock.unlock();
        std::exception_ptr error;
        try {
          solve(v);
        } catch (...) {
          error = std::current_exception();
        }
        m.piece_done();
        lock.lock();
        --busy;
        ++done;
        if (error && !failure) failure = error;
        if (parent[v] >= 0 && --waiting[parent[v]] == 0) ready.push_back(parent[v]);
        wake.notify_all();
      }
      wake.notify_all();
    };
    m.set_workers(workers);
    std::vector<std::thread> threads;
    for (int w = 1; w < workers; ++w) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
  }
  std::vector<std::vector<int>> out;
  std::vector<int> stack;
  for (int v = 0; v < k; ++v)
    if (parent[v] < 0) stack.push_back(v);
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    out.push_back(best_set[v]);
    for (int h : best_hanging[v]) stack.push_back(h);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Fewest cells over every subset of the piece tree's edges (at most 24 pieces).
std::vector<std::vector<int>> exhaustive(Merger& m) {
  const int k = m.pieces();
  if (k > 24) throw Error("--merge exhaustive takes at most 24 pieces (this plan has " + std::to_string(k) + ")");
  std::vector<std::pair<int, int>> edges;
  for (int p = 0; p < k; ++p)
    for (int q : m.adjacent(p))
      if (p < q) edges.emplace_back(p, q);
  std::optional<Cost> best;
  std::vector<std::vector<int>> best_cells;
  for (unsigned long mask = 0; mask < (1ul << edges.size()); ++mask) {
    std::vector<int> parent(k);
    std::iota(parent.begin(), parent.end(), 0);
    const std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (mask >> e & 1) parent[find(edges[e].first)] = find(edges[e].second);
    std::map<int, std::vector<int>> groups;
    for (int p = 0; p < k; ++p) groups[find(p)].push_back(p);
    Cost c;
    bool ok = true;
    std::vector<std::vector<int>> cells;
    for (auto& [root, ids] : groups) {
      const Option& o = m.option(ids);
      if (!o.feasible) {
        ok = false;
        break;
      }
      c = Cost{c.guards + o.count, std::max(c.ratio, o.ratio)};
      cells.push_back(ids);
    }
    if (ok && (!best || c < *best)) {
      best = c;
      best_cells = cells;
    }
  }
  std::sort(best_cells.begin(), best_cells.end());
  return best_cells;
}

/// The delivered cell of the pieces `ids` formed as `o`.
MergedCell cell_of(const std::vector<int>& ids, const Option& o) {
  MergedCell c;
  c.pieces = ids;
  c.vertices = o.vertices;
  c.guards = o.guards;
  for (GuardCell& g : c.guards) g.pieces = ids;
  c.speed_ratio = o.ratio;
  c.check = o.check;
  return c;
}

/// Every connected set of at most options.merge_mobile_group pieces that one mobile guard holds,
/// proved within the cap (merge_report's `candidates`), in the order of their pieces.
std::vector<MergedCell> mobile_candidates(Merger& m, const SolveOptions& options, double cap) {
  const int k = m.pieces();
  std::vector<std::vector<int>> sets, level;
  for (int p = 0; p < k; ++p) level.push_back({p});
  sets = level;
  for (int size = 2; size <= options.merge_mobile_group; ++size) {
    std::vector<std::vector<int>> next;
    for (const std::vector<int>& s : level)
      for (int p : s)
        for (int q : m.adjacent(p))
          if (!std::binary_search(s.begin(), s.end(), q)) {
            std::vector<int> u = s;
            u.insert(std::upper_bound(u.begin(), u.end(), q), q);
            next.push_back(std::move(u));
          }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    for (const std::vector<int>& u : next)
      if (m.mobile_allowed(u)) sets.push_back(u);
    level = std::move(next);
  }
  // Formed ahead of need, like the optimal merge's idle cores do: not counted, and a set whose
  // forming fails is left out (the cell plan's own cells were formed by plain calls already).
  const int workers = m.parallel() ? m.threads() : 1;
  parallel_for(static_cast<int>(sets.size()), workers, [&](int i, int) { m.option(sets[i], sets[i].size() > 1, true); });
  std::vector<Option*> kept;
  for (const std::vector<int>& ids : sets) {
    Option& o = m.entry(ids);
    if (o.error || !o.feasible || o.count != 1 || o.guards.size() != 1 || o.guards[0].kind != GuardKind::kMobile ||
        !(o.ratio <= cap) || !o.check.ok())
      continue;
    kept.push_back(&o);
  }
  parallel_for(static_cast<int>(kept.size()), workers, [&](int i, int) { m.refine(*kept[i]); });
  std::vector<MergedCell> out;
  for (const Option* o : kept)
    if (o->check.ok() && o->ratio <= cap) out.push_back(cell_of(o->pieces, *o));
  return out;
}

}  // namespace

void merge_report(Report& report, const SolveOptions& options, const ProgressFn& progress,
                  std::vector<MergedCell>* candidates) {
  const int k = static_cast<int>(report.partition.pieces.size());
  report.partition_guards_total = report.guards_total;
  report.partition_speed_ratio = report.speed_ratio;
  const double cap = options.max_speed_ratio ? *options.max_speed_ratio : report.speed_ratio;
  report.speed_cap = cap;
  report.merge = options.merge;
  Merger m(report, options, cap);
  m.keep_all(candidates != nullptr);
  std::vector<std::vector<int>> groups;
  switch (options.merge) {
    case MergeMethod::kNone:
      for (int p = 0; p < k; ++p) groups.push_back({p});
      break;
    case MergeMethod::kGreedy: groups = greedy(m); break;
    case MergeMethod::kOptimal: groups = optimal(m, options.merge_group); break;
    case MergeMethod::kExhaustive: groups = exhaustive(m); break;
  }
  if (progress) progress("  merged " + std::to_string(k) + " pieces into " + std::to_string(groups.size()) + " cells");
  report.cells.clear();
  report.guards_total = 0;
  report.speed_ratio = 0;
  // Tighten the kept mobile cells (proofs only: re-entrant), one worker per core.
  std::vector<Option*> kept;
  for (const std::vector<int>& ids : groups) kept.push_back(&m.option_for_update(ids));
  parallel_for(static_cast<int>(kept.size()), worker_threads(options), [&](int i, int) { m.refine(*kept[i]); });
  for (std::size_t g = 0; g < groups.size(); ++g) {
    MergedCell c = cell_of(groups[g], *kept[g]);
    report.guards_total += static_cast<int>(c.guards.size());
    report.speed_ratio = std::max(report.speed_ratio, c.speed_ratio);
    report.cells.push_back(std::move(c));
  }
  report.merge_candidates = m.tested();
  report.merge_mobile_tried = m.mobile_tried();
  if (candidates) {
    *candidates = mobile_candidates(m, options, cap);
    if (progress) progress("  " + std::to_string(candidates->size()) + " proved mobile cells to offer a mixed plan");
  }
}

std::vector<int> reform_cells(Report& report, const SolveOptions& options, const std::vector<MergedCell>& forced) {
  const int k = static_cast<int>(report.partition.pieces.size());
  std::vector<int> forced_of(k, -1);
  for (std::size_t i = 0; i < forced.size(); ++i)
    for (int p : forced[i].pieces) {
      if (p < 0 || p >= k || forced_of[p] >= 0) throw Error("internal error: forced cells that overlap");
      forced_of[p] = static_cast<int>(i);
    }
  Merger m(report, options, report.speed_cap);
  // (first piece, forced index or -1, cell), ordered by first piece as merge_report orders cells
  std::vector<std::tuple<int, int, MergedCell>> ordered;
  for (const MergedCell& c : report.cells) {
    if (std::none_of(c.pieces.begin(), c.pieces.end(), [&](int p) { return forced_of[p] >= 0; })) {
      ordered.emplace_back(c.pieces.front(), -1, c);
      continue;
    }
    for (int p : c.pieces)
      if (forced_of[p] < 0) ordered.emplace_back(p, -1, cell_of({p}, m.option({p}, false)));
  }
  for (std::size_t i = 0; i < forced.size(); ++i)
    ordered.emplace_back(forced[i].pieces.front(), static_cast<int>(i), forced[i]);
  std::sort(ordered.begin(), ordered.end(),
            [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
  std::vector<int> at(forced.size(), -1);
  report.cells.clear();
  report.guards_total = 0;
  report.speed_ratio = 0;
  for (auto& [first, f, c] : ordered) {
    if (f >= 0) at[f] = static_cast<int>(report.cells.size());
    report.guards_total += static_cast<int>(c.guards.size());
    report.speed_ratio = std::max(report.speed_ratio, c.speed_ratio);
    report.cells.push_back(std::move(c));
  }
  return at;
}

}  // namespace guardspeed
