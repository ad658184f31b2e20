#include "strategy/plan_guards.h"

#include <algorithm>
#include <tuple>

#include "geometry/exact_geometry.h"
#include "geometry/star_region.h"

namespace guardspeed {

namespace {

Guard static_guard(const PieceGeometry& g, int part) {
  Guard guard;
  guard.kind = GuardKind::kStatic;
  guard.position = g.kernel_point;
  guard.part = part;
  return guard;
}

PiecePart make_part(const std::vector<Point>& points, std::vector<int> vertices) {
  PiecePart part;
  part.geometry = analyse_piece(points, vertices);
  part.plan = part.geometry.kernel_empty() ? PlanKind::kMobile : PlanKind::kStatic;
  part.vertices = std::move(vertices);
  return part;
}

}  // namespace

std::pair<std::vector<int>, std::vector<int>> split_cycle(const std::vector<int>& cycle, int i, int j) {
  std::vector<int> inner(cycle.begin() + i, cycle.begin() + j + 1);
  std::vector<int> outer(cycle.begin() + j, cycle.end());
  outer.insert(outer.end(), cycle.begin(), cycle.begin() + i + 1);
  if (inner.size() > outer.size()) std::swap(inner, outer);
  // Keep each side starting at its smallest vertex index, as pieces do.
  for (auto* side : {&inner, &outer})
    std::rotate(side->begin(), std::min_element(side->begin(), side->end()), side->end());
  return {inner, outer};
}

std::vector<std::pair<int, int>> piece_diagonals(const std::vector<Point>& points,
                                                 const std::vector<int>& cycle) {
  // O'Rourke's test with closed contacts: v_i v_j is a diagonal iff it starts into the interior
  // at v_i (the in-cone test) and touches no edge not incident to v_i or v_j. Touching counts,
  // so a segment through another vertex or along an edge is rejected.
  const int m = static_cast<int>(cycle.size());
  auto at = [&](int k) -> const Point& { return points[cycle[((k % m) + m) % m]]; };
  auto in_cone = [&](int i, int j) {
    const Point &a = at(i), &b = at(j), &prev = at(i - 1), &next = at(i + 1);
    if (orientation(prev, a, next) >= 0)  // convex or straight at v_i
      return orientation(a, b, prev) > 0 && orientation(b, a, next) > 0;
    return !(orientation(a, b, next) >= 0 && orientation(b, a, prev) >= 0);
  };
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < m; ++i)
    for (int j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;
      if (!in_cone(i, j) || !in_cone(j, i)) continue;
      bool clear = true;
      for (int k = 0; k < m && clear; ++k) {
        const int k1 = (k + 1) % m;
        if (k == i || k == j || k1 == i || k1 == j) continue;
        clear = !segments_intersect(at(i), at(j), at(k), at(k1));
      }
      if (clear) out.emplace_back(i, j);
    }
  return out;
}

PiecePlan plan_piece(const std::vector<Point>& points, const std::vector<int>& cycle) {
  PiecePlan plan;
  plan.geometry = analyse_piece(points, cycle);
  const int m = static_cast<int>(cycle.size());
  if (!plan.geometry.kernel_empty()) {
    plan.plan = PlanKind::kStatic;
    plan.guards.push_back(static_guard(plan.geometry, 0));
    return plan;
  }
  if (m != 9) {
    plan.plan = PlanKind::kMobile;
    plan.guards.push_back(Guard{GuardKind::kMobile, std::nullopt, 0});
    return plan;
  }
  // 9 edges, empty kernel: two guards across a diagonal.
  struct Candidate {
    int rank;          // 0: 6+5, 1: 4+7, 2: 3+8
    bool big_mobile;   // big side still needs a mobile guard
    Diagonal diagonal; // polygon-vertex indices, a < b
    int i, j;          // positions in the cycle
  };
  std::optional<Candidate> best;
  for (const auto& [i, j] : piece_diagonals(points, cycle)) {
    const int small = std::min(j - i + 1, m - (j - i) + 1);
    const int rank = small == 5 ? 0 : small == 4 ? 1 : 2;
    Diagonal d{std::min(cycle[i], cycle[j]), std::max(cycle[i], cycle[j])};
    Candidate c{rank, true, d, i, j};
    const auto key = [](const Candidate& x, bool big_mobile) {
      return std::make_tuple(big_mobile, x.rank, x.diagonal.a, x.diagonal.b);
    };
    // Cheap test first: can this candidate beat the best even with a static big side?
    if (best && key(c, false) >= key(*best, best->big_mobile)) continue;
    c.big_mobile = !has_kernel(points, split_cycle(cycle, i, j).second);
    if (best && key(c, c.big_mobile) >= key(*best, best->big_mobile)) continue;
    best = c;
  }
  auto [small_side, big_side] = split_cycle(cycle, best->i, best->j);
  plan.plan = PlanKind::kSplit;
  plan.split = best->diagonal;
  plan.parts = {make_part(points, std::move(small_side)), make_part(points, std::move(big_side))};
  for (int k = 0; k < 2; ++k) {
    const PiecePart& part = plan.parts[k];
    if (part.plan == PlanKind::kStatic)
      plan.guards.push_back(static_guard(part.geometry, k));
    else
      plan.guards.push_back(Guard{GuardKind::kMobile, std::nullopt, k});
  }
  return plan;
}

void static_parts(const std::vector<Point>& points, const std::vector<int>& cycle,
                  const std::function<bool(const std::vector<int>&)>& has_kernel,
                  std::vector<std::vector<int>>& parts, std::vector<Diagonal>& cuts) {
  if (cycle.size() <= 5 || has_kernel(cycle)) {
    parts.push_back(cycle);
    return;
  }
  std::vector<std::vector<int>> best;
  std::vector<Diagonal> best_cuts;
  for (const auto& d : piece_diagonals(points, cycle)) {
    auto [a, b] = split_cycle(cycle, d.first, d.second);
    std::vector<std::vector<int>> mine;
    std::vector<Diagonal> my_cuts{{std::min(cycle[d.first], cycle[d.second]), std::max(cycle[d.first], cycle[d.second])}};
    static_parts(points, a, has_kernel, mine, my_cuts);
    if (!best.empty() && mine.size() + 1 >= best.size()) continue;
    static_parts(points, b, has_kernel, mine, my_cuts);
    if (best.empty() || mine.size() < best.size()) best = std::move(mine), best_cuts = std::move(my_cuts);
    if (best.size() == 2) break;
  }
  parts.insert(parts.end(), best.begin(), best.end());
  cuts.insert(cuts.end(), best_cuts.begin(), best_cuts.end());
}

PiecePlan plan_static_piece(const std::vector<Point>& points, const std::vector<int>& cycle) {
  PiecePlan plan;
  plan.geometry = analyse_piece(points, cycle);
  if (!plan.geometry.kernel_empty()) {
    plan.plan = PlanKind::kStatic;
    plan.guards.push_back(static_guard(plan.geometry, 0));
    return plan;
  }
  std::vector<std::vector<int>> parts;
  std::vector<Diagonal> cuts;
  static_parts(points, cycle, [&](const std::vector<int>& c) { return has_kernel(points, c); }, parts, cuts);
  plan.plan = PlanKind::kSplit;
  plan.split = cuts.front();
  plan.replan_cuts.assign(cuts.begin() + 1, cuts.end());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    PiecePart part;
    part.geometry = analyse_piece(points, parts[k]);
    part.plan = PlanKind::kStatic;
    part.vertices = std::move(parts[k]);
    plan.guards.push_back(static_guard(part.geometry, static_cast<int>(k)));
    plan.parts.push_back(std::move(part));
  }
  return plan;
}

int guard_count(const PiecePlan& plan) { return static_cast<int>(plan.guards.size()); }

std::string plan_kind_name(PlanKind kind) {
  switch (kind) {
    case PlanKind::kStatic: return "static";
    case PlanKind::kMobile: return "mobile";
    case PlanKind::kSplit: return "split";
  }
  return "?";
}

}  // namespace guardspeed
