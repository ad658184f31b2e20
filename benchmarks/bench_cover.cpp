// The static cover (the art gallery problem, src/cover/) on the AGPLIB instances whose best known
// point-guard counts are in tests/data/reference: guards, certified lower bound, the ratio to the
// best known, and the time, all measured in one run.
//   bench_cover [--threads N] [--time-limit S] [--progress] [FILE...]
//   bench_cover --mixed [--no-patrols] [FILE...]: solve --plan fewest (the cell plan, and the cover
//   with proved mobile cells and patrols offered), against the best known static count.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench_data.h"
#include "cover/static_cover.h"
#include "geometry/triangulate.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"
#include "pipeline.h"

using namespace guardspeed;

int main(int argc, char** argv) {
  bench::require_data("bench_cover");
  cover::StaticCoverOptions options;
  options.threads = 2;
  std::vector<std::string> files;
  bool verbose = false, mixed = false, no_patrols = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--progress")) { verbose = true; continue; }
    if (!std::strcmp(argv[i], "--mixed")) { mixed = true; continue; }
    if (!std::strcmp(argv[i], "--no-patrols")) { no_patrols = true; continue; }
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) options.threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--time-limit") && i + 1 < argc) options.time_limit_seconds = std::atof(argv[++i]);
    else files.push_back(argv[i]);
  }
  const std::filesystem::path data(GUARDSPEED_DATA_DIR);
  std::map<std::string, int> best;
  std::ifstream tsv(data.parent_path() / "reference" / "agplib_best_known_guards.tsv");
  std::string line;
  std::getline(tsv, line);
  std::vector<std::string> reference;
  while (std::getline(tsv, line)) {
    std::istringstream in(line);
    std::string name;
    int n = 0, g = 0;
    if (in >> name >> n >> g) best[name] = g, reference.push_back(name);
  }
  if (files.empty()) {
    for (const std::string& name : reference) {
      std::filesystem::path p = data / "agplib" / (name + ".pol");
      if (!std::filesystem::exists(p)) p = data / "with_holes" / (name + ".pol");
      files.push_back(p.string());
    }
  }
  if (mixed) {
    std::printf("%-36s %6s %6s %6s %7s %7s %7s %7s %9s %9s %7s %9s %8s\n", "instance", "n", "best", "plan", "ratio",
                "static", "mobile", "patrols", "V/Ve", "part V/Ve", "cells", "cells V/Ve", "total s");
    int sum_best = 0, sum_plan = 0, sum_cells = 0, worst_i = -1;
    double worst = 0, total = 0;
    for (std::size_t i = 0; i < files.size(); ++i) {
      const std::string stem = std::filesystem::path(files[i]).stem().string();
      SolveOptions o;
      o.plan = PlanChoice::kFewest;
      if (no_patrols) o.cover.patrol_passes = 0;
      const auto t0 = std::chrono::steady_clock::now();
      const Report r = solve_file(files[i], o);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const auto b = best.find(stem);
      const int mobile = static_cast<int>(r.cover_mobile_cells.size());
      const int stat = r.cover_delivered ? static_cast<int>(r.static_cover->guards.size()) : -1;
      const double ratio = b != best.end() ? static_cast<double>(r.guards_total) / b->second : 0;
      // The plan's speed against the partition's own (the merge's cap): never above it.
      const bool above = r.speed_ratio > r.partition_speed_ratio;
      std::printf("%-36s %6d %6s %6d %7.3f %7s %7d %7d %9.4f %9.4f %7d %9.4f %8.2f %s%s\n", stem.c_str(), r.input_vertices,
                  b != best.end() ? std::to_string(b->second).c_str() : "-", r.guards_total, ratio,
                  stat < 0 ? "cells" : std::to_string(stat).c_str(), mobile, r.cover_patrols(), r.speed_ratio,
                  r.partition_speed_ratio, r.cell_guards_total, r.cell_speed_ratio, s, r.proved() ? "proved" : "NOT PROVED",
                  above ? " ABOVE THE PARTITION'S SPEED" : "");
      std::fflush(stdout);
      total += s;
      if (b != best.end()) {
        sum_best += b->second, sum_plan += r.guards_total, sum_cells += r.cell_guards_total;
        if (ratio > worst) worst = ratio, worst_i = static_cast<int>(i);
      }
    }
    if (sum_best > 0)
      std::printf("summed: best known static %d, --plan fewest %d (%.4fx), the cell plan %d (%.4fx); worst %.3fx (%s); "
                  "%.1f s in all\n",
                  sum_best, sum_plan, static_cast<double>(sum_plan) / sum_best, sum_cells,
                  static_cast<double>(sum_cells) / sum_best, worst,
                  worst_i >= 0 ? std::filesystem::path(files[worst_i]).stem().c_str() : "-", total);
    return 0;
  }
  std::printf("%-36s %6s %5s %6s %6s %7s %5s %6s %7s %8s %8s %8s %s\n", "instance", "n", "holes", "best", "cover",
              "ratio", "lower", "rounds", "wit", "cand", "ilp s", "total s", "proof");
  int sum_best = 0, sum_cover = 0, sum_lower = 0, worst_i = -1;
  double worst = 0, total_s = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string stem = std::filesystem::path(files[i]).stem().string();
    const auto t0 = std::chrono::steady_clock::now();
    const Polygon polygon = validate_polygon(read_polygon(files[i]));
    const Triangulation tri = triangulate_polygon(polygon);
    const cover::StaticCover c = cover::solve_static_cover(polygon, tri, options, [&](const std::string& m) {
      if (verbose) std::fprintf(stderr, "%s\n", m.c_str());
    });
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string check = c.verdict == cover::CoverVerdict::kProved ? cover::check_cover_proof(polygon, tri, c) : c.reason;
    int n = polygon.size();
    for (const auto& h : polygon.holes) n += static_cast<int>(h.size());
    const auto b = best.find(stem);
    const int guards = static_cast<int>(c.guards.size());
    const double ratio = b != best.end() ? static_cast<double>(guards) / b->second : 0;
    std::printf("%-36s %6d %5zu %6s %6d %7.3f %5d %6d %7d %8d %8.2f %8.2f %s\n", stem.c_str(), n, polygon.holes.size(),
                b != best.end() ? std::to_string(b->second).c_str() : "-", guards, ratio, c.lower_bound(), c.iterations,
                c.witnesses, c.candidates, c.ilp_seconds, s, check.empty() ? "proved" : check.c_str());
    std::fflush(stdout);
    total_s += s;
    if (b != best.end()) {
      sum_best += b->second, sum_cover += guards, sum_lower += c.lower_bound();
      if (ratio > worst) worst = ratio, worst_i = static_cast<int>(i);
    }
  }
  if (sum_best > 0)
    std::printf("summed over instances with a best known count: best known %d, cover %d (%.4fx), lower bound %d; "
                "worst %.3fx (%s); %.1f s in all\n",
                sum_best, sum_cover, static_cast<double>(sum_cover) / sum_best, sum_lower, worst,
                worst_i >= 0 ? std::filesystem::path(files[worst_i]).stem().c_str() : "-", total_s);
  return 0;
}
