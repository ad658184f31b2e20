// bench_roadmaps: roadmap choices on a seeded sample of mobile pieces of the shared polygons.
// For each OMPL planner and time budget: success rate, leg length over the exact leg's (median,
// 95th percentile, max), the resulting V_g* over the exact roadmap's, and time per leg; beside the
// exact builder's time per leg, all measured in this one run. Writes CSV and OMPL benchmark logs.
//
// usage: bench_roadmaps [--pieces N] [--out DIR] [--quick] [--exact-only]
// (--exact-only times the exact builder alone, repeated 200 times, for profiling it.)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "bench_data.h"
#include "geodesic.h"
#include "geometry/exact_geometry.h"
#include "geometry/star_region.h"
#include "ompl_roadmap.h"
#include "pipeline.h"
#include "speed_program.h"

namespace {

using namespace guardspeed;
using Clock = std::chrono::steady_clock;

/// A point-to-point leg inside a piece whose ends do not see each other (it must bend).
struct BentLeg {
  std::vector<Point> ring;
  Point from, to;
  double exact = 0;
};

struct Sample {
  std::string name;
  std::vector<Point> points;     // the whole polygon
  std::vector<int> cycle;        // the mobile sub-polygon
  std::vector<int> reflex;
  std::vector<std::vector<Point>> stars;
  Roadmap exact;
  double exact_ratio = 0;
  /// The star region a spoke goes to.
  const std::vector<Point>& star_of(const Spoke& spoke) const {
    return stars[std::find(reflex.begin(), reflex.end(), spoke.corner) - reflex.begin()];
  }
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

}  // namespace

int main(int argc, char** argv) {
  guardspeed::bench::require_data("bench_roadmaps");
  int wanted = 30;
  bool quick = false, exact_only = false;
  std::string out_dir = "bench_roadmaps_out";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--pieces") && i + 1 < argc) {
      wanted = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else if (!std::strcmp(argv[i], "--exact-only")) {
      exact_only = true;
    } else {
      std::cerr << "usage: bench_roadmaps [--pieces N] [--out DIR] [--quick] [--exact-only]\n";
      return 1;
    }
  }
  if (quick) wanted = std::min(wanted, 6);
  std::filesystem::create_directories(out_dir);
  const char* files[] = {"agplib/random-500-1.pol", "agplib/random-1000-1.pol", "agplib/randsimple-500-1.pol",
                         "agplib/randsimple-1000-1.pol", "agplib/randvon-500-1.pol", "agplib/vonkoch-500-1.pol",
                         "agplib/StSerninH.pol", "ipa_csv/mei-5.csv", "office_like/simple_1600_1.graphml.xz",
                         "sbd_cgal_poly/srpg_octa0000117.poly", "sbd_cgal_poly/srpg_iso0000245.poly"};
  SolveOptions paper_plan;  // the programs as planned, before verification re-plans any
  paper_plan.verify = false;
  std::vector<Sample> all;
  for (const char* f : files) {
    std::cerr << "bench_roadmaps: planning " << f << "\n";
    const Report r = solve_file(std::string(GUARDSPEED_DATA_DIR) + "/" + f, paper_plan);
    for (std::size_t k = 0; k < r.plans.size(); ++k)
      for (const MobilePlan& m : r.mobile[k]) {
        Sample s;
        s.name = std::string(f) + "#" + std::to_string(k);
        s.points = r.polygon.vertices;
        const PiecePlan& plan = r.plans[k];
        s.cycle = plan.plan == PlanKind::kSplit ? plan.parts[m.part].vertices : r.partition.pieces[k].vertices;
        const PieceGeometry& g = plan.plan == PlanKind::kSplit ? plan.parts[m.part].geometry : plan.geometry;
        s.reflex = g.reflex;
        for (int c : g.reflex) {
          const int pos = static_cast<int>(std::find(s.cycle.begin(), s.cycle.end(), c) - s.cycle.begin());
          s.stars.push_back(exact_star_region(s.points, s.cycle, pos));
        }
        s.exact = m.roadmap;
        s.exact_ratio = m.closed_form_ratio;
        all.push_back(std::move(s));
      }
  }
  // Every piece with a bent leg first, then seeded random others, up to the wanted number.
  auto bent = [](const Spoke& sp) { return sp.path.points.size() > 2; };
  std::mt19937 rng(2026);
  std::shuffle(all.begin(), all.end(), rng);
  std::stable_partition(all.begin(), all.end(), [&](const Sample& s) {
    return std::any_of(s.exact.spokes.begin(), s.exact.spokes.end(), bent);
  });
  if (static_cast<int>(all.size()) > wanted) all.resize(wanted);
  std::size_t legs = 0, bent_legs = 0;
  for (const Sample& s : all) {
    legs += s.exact.spokes.size();
    bent_legs += std::count_if(s.exact.spokes.begin(), s.exact.spokes.end(), bent);
  }

  // Bent legs: the roadmap legs of real pieces hardly ever bend (the hub sees its spoke ends), so
  // the hard case is measured on synthetic legs: seeded random pairs of points of the same pieces
  // that do not see each other, two per piece where the piece allows.
  std::vector<BentLeg> bent_set;
  for (const Sample& s : all) {
    const auto ring = cycle_points(s.points, s.cycle);
    const roadmap::PieceGeodesics geo(ring);
    const BoxD box = bounding_box(ring);
    std::uniform_real_distribution<double> ux(box.x0, box.x1), uy(box.y0, box.y1);
    std::vector<Point> inside;
    for (int t = 0; t < 400 && inside.size() < 24; ++t) {
      const Point q{Rational(ux(rng)), Rational(uy(rng))};
      if (locate_in_polygon(ring, q) > 0) inside.push_back(q);
    }
    int found = 0;
    for (std::size_t i = 0; i < inside.size() && found < 2; ++i)
      for (std::size_t j = i + 1; j < inside.size() && found < 2; ++j)
        if (!geo.visible(inside[i], inside[j])) {
          bent_set.push_back({ring, inside[i], inside[j], geo.shortest_path(inside[i], inside[j]).length});
          ++found;
        }
  }
  bent_legs = bent_set.size();

  // The exact builder on the same legs (hub -> nearest point of each star region), best of 5,
  // over all legs and over the bent ones.
  const int reps = exact_only ? 200 : 5;
  double exact_all = 1e300, exact_bent = 1e300;
  for (int rep = 0; rep < reps; ++rep) {
    double t_all = 0, sink = 0;
    for (const Sample& s : all)
      for (std::size_t j = 0; j < s.exact.spokes.size(); ++j) {
        const auto t0 = Clock::now();
        const roadmap::PieceGeodesics geo(cycle_points(s.points, s.cycle));
        sink += geo.shortest_path(std::vector<Point>{s.exact.hub}, s.star_of(s.exact.spokes[j])).length;
        t_all += std::chrono::duration<double>(Clock::now() - t0).count();
      }
    const auto t0 = Clock::now();
    for (const BentLeg& leg : bent_set) sink += roadmap::PieceGeodesics(leg.ring).shortest_path(leg.from, leg.to).length;
    exact_all = std::min(exact_all, t_all);
    exact_bent = std::min(exact_bent, std::chrono::duration<double>(Clock::now() - t0).count());
    if (sink < 0) std::cerr << sink;
  }
  // The exact builder point to point, between the same hub and spoke end (the time-to-1% table's p2p task).
  double exact_p2p = 1e300;
  for (int rep = 0; rep < reps; ++rep) {
    double t = 0, sink = 0;
    for (const Sample& s : all)
      for (const Spoke& spoke : s.exact.spokes) {
        const auto t0 = Clock::now();
        const roadmap::PieceGeodesics geo(cycle_points(s.points, s.cycle));
        sink += geo.shortest_path(s.exact.hub, spoke.path.points.back()).length;
        t += std::chrono::duration<double>(Clock::now() - t0).count();
      }
    exact_p2p = std::min(exact_p2p, t);
    if (sink < 0) std::cerr << sink;
  }
  const double exact_ms_per_p2p = 1000 * exact_p2p / legs;
  const double exact_ms_per_leg = 1000 * exact_all / legs;
  const double exact_ms_per_bent = bent_legs ? 1000 * exact_bent / bent_legs : 0;

  std::printf("%zu mobile pieces, %zu roadmap legs (seeded sample), %zu synthetic bent legs in the same pieces\n"
              "exact builder: %.4f ms per roadmap leg (hub to star region), %.4f ms per bent leg (set-up included)\n"
              "exact shortest path point to point, between the same hub and spoke end: %.4f ms per leg\n\n",
              all.size(), legs, bent_legs, exact_ms_per_leg, exact_ms_per_bent, exact_ms_per_p2p);
  if (exact_only) return 0;
  std::printf("%-16s %7s %8s %9s %9s %9s %9s %9s %9s %9s | %8s %9s %9s %9s\n", "planner", "budget", "success",
              "len med", "len p95", "len max", "V med", "V max", "ms/leg", "vs exact", "bent ok", "bent max",
              "ms/bent", "vs exact");
  std::ofstream csv(out_dir + "/bench_roadmaps.csv");
  csv << "planner,budget_s,legs,solved,len_ratio_median,len_ratio_p95,len_ratio_max,v_ratio_median,v_ratio_max,"
         "ms_per_leg,time_over_exact,bent_legs,bent_solved,bent_len_ratio_max,bent_ms_per_leg\n";
  const std::vector<double> budgets = quick ? std::vector<double>{0.01, 0.1} : std::vector<double>{0.01, 0.1, 1.0};
  std::string fastest, fastest_bent, fastest_both;
  double fastest_ms = 1e300, fastest_bent_ms = 1e300, fastest_both_ms = 1e300;
  const double exact_ms_per_any = 1000 * (exact_all + exact_bent) / (legs + bent_legs);
  for (roadmap::OmplPlanner p : roadmap::all_ompl_planners())
    for (double budget : budgets) {
      std::cerr << "bench_roadmaps: " << roadmap::ompl_planner_name(p) << " " << budget << " s\n";
      std::vector<double> len_ratio, v_ratio, bent_ratio;
      int solved = 0, bent_solved = 0;
      double seconds = 0, bent_seconds = 0;
      for (const Sample& s : all) {
        const auto ring = cycle_points(s.points, s.cycle);
        Roadmap r = s.exact;
        bool all_solved = true;
        for (Spoke& spoke : r.spokes) {
          const auto leg = roadmap::plan_ompl_leg_to_region(ring, spoke.path.points.front(), s.star_of(spoke),
                                                            roadmap::OmplOptions{p, budget, 1});
          seconds += leg.seconds;
          if (!leg.solved) {
            all_solved = false;
            continue;
          }
          ++solved;
          len_ratio.push_back(spoke.path.length > 0 ? leg.path.length / spoke.path.length : 1.0);
          spoke.path = leg.path;
        }
        if (all_solved && s.exact_ratio > 0)
          v_ratio.push_back(solvers::solve_closed_form(solvers::make_speed_program(s.points, s.reflex, r, 1)).ratio /
                            s.exact_ratio);
      }
      for (const BentLeg& b : bent_set) {
        const auto leg = roadmap::plan_ompl_leg(b.ring, b.from, b.to, roadmap::OmplOptions{p, budget, 1});
        bent_seconds += leg.seconds;
        if (!leg.solved) continue;
        ++bent_solved;
        bent_ratio.push_back(leg.path.length / b.exact);
      }
      const double ms = 1000 * seconds / legs;
      const double bent_ms = bent_legs ? 1000 * bent_seconds / bent_legs : 0;
      const double med = quantile(len_ratio, 0.5);
      std::printf("%-16s %7.2f %7.0f%% %9.5f %9.5f %9.5f %9.5f %9.5f %9.3f %8.0fx | %3d/%-4zu %9.5f %9.3f %8.0fx\n",
                  roadmap::ompl_planner_name(p).c_str(), budget, 100.0 * solved / legs, med, quantile(len_ratio, 0.95),
                  quantile(len_ratio, 1.0), quantile(v_ratio, 0.5), quantile(v_ratio, 1.0), ms, ms / exact_ms_per_leg,
                  bent_solved, bent_legs, quantile(bent_ratio, 1.0), bent_ms,
                  exact_ms_per_bent > 0 ? bent_ms / exact_ms_per_bent : 0.0);
      csv << roadmap::ompl_planner_name(p) << ',' << budget << ',' << legs << ',' << solved << ',' << med << ','
          << quantile(len_ratio, 0.95) << ',' << quantile(len_ratio, 1.0) << ',' << quantile(v_ratio, 0.5) << ','
          << quantile(v_ratio, 1.0) << ',' << ms << ',' << ms / exact_ms_per_leg << ',' << bent_legs << ','
          << bent_solved << ',' << quantile(bent_ratio, 1.0) << ',' << bent_ms << '\n';
      const bool all_within = solved == static_cast<int>(legs) && quantile(len_ratio, 1.0) <= 1.01;
      if (all_within && ms < fastest_ms) {
        fastest_ms = ms;
        fastest = roadmap::ompl_planner_name(p) + " at " + std::to_string(budget) + " s";
      }
      const bool bent_within =
          bent_legs && bent_solved == static_cast<int>(bent_legs) && quantile(bent_ratio, 1.0) <= 1.01;
      if (bent_within && bent_ms < fastest_bent_ms) {
        fastest_bent_ms = bent_ms;
        fastest_bent = roadmap::ompl_planner_name(p) + " at " + std::to_string(budget) + " s";
      }
      const double both_ms = 1000 * (seconds + bent_seconds) / (legs + bent_legs);
      if (all_within && bent_within && both_ms < fastest_both_ms) {
        fastest_both_ms = both_ms;
        fastest_both = roadmap::ompl_planner_name(p) + " at " + std::to_string(budget) + " s";
      }
    }
  std::printf("\nlen = OMPL leg length / exact leg length; V = closed-form V_g* with OMPL legs / with exact legs\n");
  std::printf("roadmap legs are spokes: from the hub to any point of the corner's star region, as the exact builder "
              "solves them; bent legs are point to point\n");

  // Time to come within 1% of the exact length: each planner stops as soon as its path is at most
  // 1.01 times the exact leg (OMPL's cost threshold), capped at `cap`. On the spoke task and, for
  // comparison, on the point-to-point task that is given the exact builder's spoke end as its goal.
  const double cap = 0.1;
  std::printf("\ntime to come within 1%% of the exact length (the planner stops there; capped at %.2f s)\n", cap);
  std::printf("%-16s | %7s %9s %9s %9s %9s | %7s %9s %9s %9s %9s\n", "planner", "spokes", "ms med", "ms max",
              "ms/leg", "vs exact", "p2p", "ms med", "ms max", "ms/leg", "vs exact");
  std::ofstream csv1(out_dir + "/bench_roadmaps_time_to_1pct.csv");
  csv1 << "planner,cap_s,legs,spokes_reached,spoke_ms_median,spoke_ms_max,spoke_ms_per_leg,spoke_time_over_exact,"
          "p2p_reached,p2p_ms_median,p2p_ms_max,p2p_ms_per_leg,p2p_time_over_exact\n";
  std::string fastest_1pct, fastest_1pct_p2p;
  double fastest_1pct_ms = 1e300, fastest_1pct_p2p_ms = 1e300;
  for (roadmap::OmplPlanner p : roadmap::all_ompl_planners()) {
    std::cerr << "bench_roadmaps: time to 1% with " << roadmap::ompl_planner_name(p) << "\n";
    std::vector<double> ms_spoke, ms_p2p;
    double sum_spoke = 0, sum_p2p = 0;
    for (const Sample& s : all) {
      const auto ring = cycle_points(s.points, s.cycle);
      for (const Spoke& spoke : s.exact.spokes) {
        const double target = 1.01 * spoke.path.length;
        const roadmap::OmplOptions o{p, cap, 1, target};
        const auto a = roadmap::plan_ompl_leg_to_region(ring, s.exact.hub, s.star_of(spoke), o);
        sum_spoke += a.seconds;
        if (a.solved && a.path.length <= target) ms_spoke.push_back(1000 * a.seconds);
        const auto b = roadmap::plan_ompl_leg(ring, s.exact.hub, spoke.path.points.back(), o);
        sum_p2p += b.seconds;
        if (b.solved && b.path.length <= target) ms_p2p.push_back(1000 * b.seconds);
      }
    }
    const double spoke_ms = 1000 * sum_spoke / legs, p2p_ms = 1000 * sum_p2p / legs;
    const std::string name = roadmap::ompl_planner_name(p);
    std::printf("%-16s | %3zu/%-3zu %9.3f %9.3f %9.3f %8.0fx | %3zu/%-3zu %9.3f %9.3f %9.3f %8.0fx\n", name.c_str(),
                ms_spoke.size(), legs, quantile(ms_spoke, 0.5), quantile(ms_spoke, 1.0), spoke_ms,
                spoke_ms / exact_ms_per_leg, ms_p2p.size(), legs, quantile(ms_p2p, 0.5), quantile(ms_p2p, 1.0), p2p_ms,
                p2p_ms / exact_ms_per_p2p);
    csv1 << name << ',' << cap << ',' << legs << ',' << ms_spoke.size() << ',' << quantile(ms_spoke, 0.5) << ','
         << quantile(ms_spoke, 1.0) << ',' << spoke_ms << ',' << spoke_ms / exact_ms_per_leg << ',' << ms_p2p.size()
         << ',' << quantile(ms_p2p, 0.5) << ',' << quantile(ms_p2p, 1.0) << ',' << p2p_ms << ','
         << p2p_ms / exact_ms_per_p2p << '\n';
    if (ms_spoke.size() == legs && spoke_ms < fastest_1pct_ms) {
      fastest_1pct_ms = spoke_ms;
      fastest_1pct = name;
    }
    if (ms_p2p.size() == legs && p2p_ms < fastest_1pct_p2p_ms) {
      fastest_1pct_p2p_ms = p2p_ms;
      fastest_1pct_p2p = name;
    }
  }
  std::printf("ms = wall time until the planner stops, set-up included; vs exact = over the exact builder's spoke "
              "(%.4f ms) or its point-to-point leg (%.4f ms)\n\n",
              exact_ms_per_leg, exact_ms_per_p2p);
  if (fastest_1pct.empty())
    std::printf("time to 1%%, spokes: no planner came within 1%% on every spoke in %.2f s, %.0fx the exact builder's "
                "time per spoke\n",
                cap, 1000 * cap / exact_ms_per_leg);
  else
    std::printf("time to 1%%, spokes: fastest is %s, %.3f ms per spoke = %.0fx the exact builder\n",
                fastest_1pct.c_str(), fastest_1pct_ms, fastest_1pct_ms / exact_ms_per_leg);
  if (!fastest_1pct_p2p.empty())
    std::printf("time to 1%%, point to point with the exact spoke end given: fastest is %s, %.3f ms per leg = %.0fx "
                "the exact point-to-point leg\n",
                fastest_1pct_p2p.c_str(), fastest_1pct_p2p_ms, fastest_1pct_p2p_ms / exact_ms_per_p2p);

  if (fastest.empty())
    std::printf("no planner and budget solved every spoke within 1%% of the exact length\n");
  else
    std::printf("fastest planner solving every spoke within 1%% of the exact length: %s, %.2f ms per leg = %.0fx the "
                "exact builder\n",
                fastest.c_str(), fastest_ms, fastest_ms / exact_ms_per_leg);
  if (fastest_bent.empty())
    std::printf("no planner and budget solved every bent leg within 1%% of the exact length\n");
  else
    std::printf("bent legs only: %s, %.2f ms per leg = %.0fx the exact builder\n", fastest_bent.c_str(),
                fastest_bent_ms, fastest_bent_ms / exact_ms_per_bent);
  if (fastest_both.empty())
    std::printf("no planner and budget solved every leg, roadmap and bent, within 1%% of the exact length\n");
  else
    std::printf("every leg, roadmap and bent: %s, %.2f ms per leg = %.0fx the exact builder (%.4f ms per leg)\n",
                fastest_both.c_str(), fastest_both_ms, fastest_both_ms / exact_ms_per_any, exact_ms_per_any);
  // The goal: the exact builder at least 100x faster than the fastest planner that comes within 1%
  // of the exact length on every spoke (run to its budget, or stopped there).
  {
    const double best = std::min(fastest_ms, fastest_1pct_ms);
    if (best < 1e300) {
      const double ratio = best / exact_ms_per_leg;
      std::printf("goal (exact builder >= 100x faster than the fastest planner within 1%% on every spoke): %s, %.0fx\n",
                  ratio >= 100 ? "met" : "NOT met", ratio);
    } else {
      std::printf("goal (exact builder >= 100x faster than the fastest planner within 1%% on every spoke): met, no "
                  "planner came within 1%% on every spoke at any budget up to %g s (%.0fx the exact builder's time per "
                  "spoke)\n",
                  budgets.back(), 1000 * budgets.back() / exact_ms_per_leg);
    }
  }

  // OMPL's own log format for the first bent legs (every planner, 10 runs).
  for (std::size_t t = 0; t < std::min<std::size_t>(quick ? 1 : 3, bent_set.size()); ++t) {
    const std::string path = out_dir + "/bent" + std::to_string(t) + ".log";
    roadmap::write_ompl_benchmark_log(bent_set[t].ring, bent_set[t].from, bent_set[t].to, 0.1, quick ? 2 : 10,
                                      "bent leg " + std::to_string(t), path);
    std::printf("OMPL benchmark log: %s (bent leg, exact length %.6g)\n", path.c_str(), bent_set[t].exact);
  }
  // And for the longest roadmap legs.
  std::vector<std::pair<double, std::pair<int, int>>> longest;
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = 0; j < all[i].exact.spokes.size(); ++j)
      longest.push_back({(bent(all[i].exact.spokes[j]) ? 1e300 : 0) + all[i].exact.spokes[j].path.length,
                         {static_cast<int>(i), static_cast<int>(j)}});
  std::sort(longest.rbegin(), longest.rend());
  for (std::size_t t = 0; t < std::min<std::size_t>(quick ? 1 : 3, longest.size()); ++t) {
    const Sample& s = all[longest[t].second.first];
    const Spoke& spoke = s.exact.spokes[longest[t].second.second];
    const std::string path = out_dir + "/leg" + std::to_string(t) + ".log";
    roadmap::write_ompl_benchmark_log(cycle_points(s.points, s.cycle), spoke.path.points.front(), s.star_of(spoke), 0.1,
                                      quick ? 2 : 10, s.name + " spoke to star region", path);
    std::printf("OMPL benchmark log: %s (%s, exact length %.6g)\n", path.c_str(), s.name.c_str(), spoke.path.length);
  }
  std::printf("CSV: %s/bench_roadmaps.csv\n", out_dir.c_str());
  return 0;
}
