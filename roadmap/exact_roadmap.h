#pragma once
/// @file exact_roadmap.h
/// Stage 6, plan: the hub-and-spoke roadmap of a mobile piece with exact geodesic legs (model §4).
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "types.h"

namespace guardspeed::roadmap {

/// Scores a candidate roadmap (lower is better), e.g. by its closed-form speed ratio.
using RoadmapScore = std::function<double(const Roadmap&)>;

/// The exact roadmap of the piece `cycle` of `points`, whose reflex vertices are `reflex`
/// (polygon-vertex indices) with exact star regions `star_regions` (same order).
///
/// Hub candidates: both ends of the shortest path between every two star regions, and a common
/// point of every two star regions that meet. For a hub h, every corner whose star region does
/// not contain h gets a spoke: the shortest path from h to that star region. The candidate with
/// the lowest score wins; ties go to the earlier candidate, so the result is deterministic.
/// For two disjoint star regions this is the paper's single leg of length |gamma_p|.
Roadmap build_exact_roadmap(const std::vector<Point>& points, const std::vector<int>& cycle,
                            const std::vector<int>& reflex,
                            const std::vector<std::vector<Point>>& star_regions,
                            const RoadmapScore& score);

/// build_exact_roadmap's roadmap when its score is at most `limit`; otherwise nothing, found
/// without building the candidates whose bound already exceeds `limit` (a merge asks only
/// whether a union can be held within its speed cap).
std::optional<Roadmap> build_exact_roadmap_within(const std::vector<Point>& points, const std::vector<int>& cycle,
                                                  const std::vector<int>& reflex,
                                                  const std::vector<std::vector<Point>>& star_regions,
                                                  const RoadmapScore& score, double limit);

}  // namespace guardspeed::roadmap
