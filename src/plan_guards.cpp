#include "plan_guards.h"

#include <algorithm>
#include <tuple>

#include "exact_geometry.h"
#include "star_region.h"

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

/// The two sides of the diagonal between positions i < j of `cycle`, small side first.
std::pair<std::vector<int>, std::vector<int>> split_at(const std::vector<int>& cycle, int i, int j) {
  std::vector<int> inner(cycle.begin() + i, cycle.begin() + j + 1);
  std::vector<int> outer(cycle.begin() + j, cycle.end());
  outer.insert(outer.end(), cycle.begin(), cycle.begin() + i + 1);
  if (inner.size() > outer.size()) std::swap(inner, outer);
  // Keep each side starting at its smallest vertex index, as pieces do.
  for (auto* side : {&inner, &outer})
    std::rotate(side->begin(), std::min_element(side->begin(), side->end()), side->end());
  return {inner, outer};
}

}  // namespace

std::vector<std::pair<int, int>> piece_diagonals(const std::vector<Point>& points,
                                                 const std::vector<int>& cycle) {
  const int m = static_cast<int>(cycle.size());
  const std::vector<Point> ring = cycle_points(points, cycle);
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < m; ++i)
    for (int j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;
      bool through_vertex = false;
      for (int k = 0; k < m && !through_vertex; ++k)
        through_vertex = k != i && k != j && on_segment(ring[i], ring[j], ring[k]);
      if (!through_vertex && segment_in_polygon(ring, ring[i], ring[j])) out.emplace_back(i, j);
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
    std::pair<PiecePart, PiecePart> parts;
  };
  std::optional<Candidate> best;
  for (const auto& [i, j] : piece_diagonals(points, cycle)) {
    const int small = std::min(j - i + 1, m - (j - i) + 1);
    const int rank = small == 5 ? 0 : small == 4 ? 1 : 2;
    auto [small_side, big_side] = split_at(cycle, i, j);
    PiecePart big = make_part(points, std::move(big_side));
    Diagonal d{std::min(cycle[i], cycle[j]), std::max(cycle[i], cycle[j])};
    Candidate c{rank, big.plan == PlanKind::kMobile, d, {PiecePart{}, std::move(big)}};
    const auto key = [](const Candidate& x) {
      return std::make_tuple(x.big_mobile, x.rank, x.diagonal.a, x.diagonal.b);
    };
    if (best && key(c) >= key(*best)) continue;
    c.parts.first = make_part(points, std::move(small_side));
    best = std::move(c);
  }
  plan.plan = PlanKind::kSplit;
  plan.split = best->diagonal;
  plan.parts = {std::move(best->parts.first), std::move(best->parts.second)};
  for (int k = 0; k < 2; ++k) {
    const PiecePart& part = plan.parts[k];
    if (part.plan == PlanKind::kStatic)
      plan.guards.push_back(static_guard(part.geometry, k));
    else
      plan.guards.push_back(Guard{GuardKind::kMobile, std::nullopt, k});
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
