#include "merge/guard_front.h"

#include <algorithm>
#include <cmath>

#include "merge/merge_cells.h"
#include "pipeline.h"

namespace guardspeed {

std::vector<FrontPoint> guard_speed_front(const Report& partition, const SolveOptions& options, int max_caps,
                                          int max_mixed, const ProgressFn& progress) {
  std::vector<double> speeds;
  for (const auto& mobile : partition.mobile)
    if (!mobile.empty()) speeds.push_back(piece_speed_ratio(mobile));
  std::sort(speeds.begin(), speeds.end());
  speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
  std::vector<double> caps{0};
  const int take = std::min<int>(max_caps, static_cast<int>(speeds.size()));
  for (int i = 0; i < take; ++i)  // spread over the range, the largest always in
    caps.push_back(speeds[take == 1 ? speeds.size() - 1 : (speeds.size() - 1) * i / (take - 1)]);
  caps.push_back(partition.speed_ratio);
  caps.push_back(1e12);
  std::sort(caps.begin(), caps.end());
  caps.erase(std::unique(caps.begin(), caps.end()), caps.end());
  std::vector<FrontPoint> all;
  // The caps at which a mixed plan is tried: up to max_mixed of those above 0, spread.
  std::vector<double> mixed_caps;
  const std::vector<double> positive(caps.begin() + 1, caps.end());
  const int tries = options.verify && !partition.cut ? std::min<int>(max_mixed, static_cast<int>(positive.size())) : 0;
  for (int i = 0; i < tries; ++i)
    mixed_caps.push_back(positive[tries == 1 ? positive.size() - 1 : (positive.size() - 1) * i / (tries - 1)]);
  int n = partition.polygon.size();
  for (const auto& hole : partition.polygon.holes) n += static_cast<int>(hole.size());
  if (n > options.cover_max_vertices) mixed_caps.clear();
  for (const double cap : caps) {
    if (progress) progress("front: cap " + std::to_string(cap));
    Report q = partition;
    SolveOptions o = options;
    o.max_speed_ratio = cap;
    const bool mixed = std::find(mixed_caps.begin(), mixed_caps.end(), cap) != mixed_caps.end();
    merge_report(q, o, {}, mixed ? &q.mobile_candidates : nullptr);
    if (mixed && q.proved()) {
      // As solve --plan fewest at this cap: the merged plan's proved mobile cells offered to the cover.
      std::vector<cover::MobileCellOffer> offers = mobile_cell_offers(q);
      std::vector<double> speed;
      for (const cover::MobileCellOffer& offer : offers) speed.push_back(offer.speed_ratio);
      // Patrols at the merge's cap, as solve --plan fewest forms them.
      SolveOptions po = o;
      if (q.speed_cap > 0) po.cover.patrol_speed_cap = q.speed_cap;
      if (!offers.empty() || po.cover.patrol_speed_cap > 0) {
        if (progress) progress("front: mixed plan at cap " + std::to_string(cap));
        const CoverOutcome m = compute_static_cover(report_floor(q), po, progress, std::move(offers), &q.triangulation);
        if (m.ok() && (!m.cover->mobile_cells.empty() || !m.cover->patrols.empty())) {
          FrontPoint p;
          p.cap = cap;
          p.mixed = true;
          p.proved = true;
          p.mobile = static_cast<int>(m.cover->mobile_cells.size() + m.cover->patrols.size());
          p.guards = m.cover->total_guards();
          p.speed_ratio = cover_speed_ratio(*m.cover, speed);
          // Only where solve --plan fewest delivers it: fewer guards than the cells, or as few
          // at a lower speed.
          if (p.guards < q.guards_total || (p.guards == q.guards_total && p.speed_ratio < q.speed_ratio))
            all.push_back(p);
        }
      }
    }
    FrontPoint p;
    p.cap = cap;
    p.guards = q.guards_total;
    p.speed_ratio = q.speed_ratio;
    p.cells = static_cast<int>(q.cells.size());
    for (const GuardCell& g : guard_cells(q)) p.mobile += g.kind == GuardKind::kMobile;
    p.proved = std::all_of(q.cells.begin(), q.cells.end(), [](const MergedCell& c) { return c.check.ok(); });
    all.push_back(p);
  }
  // The static cover at cap 0, as solve --max-speed-ratio 0 would deliver it.
  if (options.verify) {
    const CoverOutcome c = compute_static_cover(report_floor(partition), options, progress);
    if (c.ok()) {
      FrontPoint p;
      p.guards = static_cast<int>(c.cover->guards.size());
      p.proved = true;
      p.static_cover = true;
      // On a tie at speed 0 solve keeps the cells: the cover then does not appear.
      const auto cells0 = std::find_if(all.begin(), all.end(), [](const FrontPoint& q) { return q.cap == 0; });
      if (cells0 == all.end() || !(cells0->proved && cells0->guards <= p.guards && cells0->speed_ratio == 0)) {
        if (cells0 != all.end()) all.erase(cells0);
        all.push_back(p);
      }
    }
  }
  // Non-dominated: no other point has at most as many guards and a lower speed, or fewer guards
  // and at most the speed. Slowest first.
  std::sort(all.begin(), all.end(), [](const FrontPoint& a, const FrontPoint& b) {
    return a.speed_ratio != b.speed_ratio ? a.speed_ratio < b.speed_ratio : a.guards < b.guards;
  });
  std::vector<FrontPoint> front;
  for (const FrontPoint& p : all)
    if (front.empty() || p.guards < front.back().guards) front.push_back(p);
  return front;
}

}  // namespace guardspeed
