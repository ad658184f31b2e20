// bench_scaling: time of each stage (read, validate, triangulate, partition, analyse) on the
// shared AGPLIB polygons (20 to 2500 vertices) and on generated polygons up to 100,000 vertices,
// against CGAL's constrained triangulation alone, all measured in this one run. Then the
// orthogonal rule (model §7) on the orthogonal ones up to its 5000-vertex cap: quadrilateralize,
// group, analyse, against the triangle rule's triangulate + partition.
//
// With --solve, instead: the whole default solve (merged, proved cell plan, one thread) of
// generated stars (`guardspeed generate star --seed 1`) read from a WKT file, against a process
// that reads, validates and runs CGAL's constrained triangulation of the same file, in CPU time,
// 10^3 up to --solve-max vertices, and the growth exponent fitted from 10^4 up (issue 24).
// `--family comb` takes generated combs (`guardspeed generate comb --teeth n/4`) instead: their
// teeth keep one shape at every size, where a star's spikes get thinner as n grows.
//
// usage: bench_scaling [--quick] [--csv FILE]
//        bench_scaling --solve [--solve-max N] [--family star|comb]
//   --quick   fewer repetitions and no 100,000-vertex fixtures (a smoke run)
//   --solve-max N   the largest star (default 100000; 1000000 takes about 5 minutes)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "bench_data.h"
#include "cgal_cdt_baseline.h"
#include "geometry/generate_polygon.h"
#include "geometry/triangulate.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"
#include "pipeline.h"
#include "partition/group_quadrilaterals.h"
#include "partition/partition.h"
#include "partition/quadrilateralize.h"
#include "strategy/plan_guards.h"

namespace {

using namespace guardspeed;
using Clock = std::chrono::steady_clock;

/// The smallest of `reps` timings of f, in milliseconds.
double best_ms(int reps, const std::function<void()>& f) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return best;
}

struct Fixture {
  std::string name;
  std::string path;            // empty for generated polygons
  std::function<Polygon()> make;
};

struct Row {
  std::string name;
  int n = 0, pieces = 0;
  double read = 0, validate = 0, triangulate = 0, partition = 0, analyse = 0, cdt = 0;
  double total() const { return read + validate + triangulate + partition + analyse; }
};

/// Times the stages on `fx`; `polygon` receives the validated polygon.
Row measure(const Fixture& fx, int reps, Polygon& polygon) {
  Row row;
  row.name = fx.name;
  RawPolygon raw;
  if (!fx.path.empty()) {
    row.read = best_ms(reps, [&] { raw = read_polygon(fx.path); });
    row.validate = best_ms(reps, [&] { polygon = validate_polygon(raw); });
  } else {
    polygon = fx.make();  // generation is not timed; validation is
    raw.ring = polygon.vertices;
    raw.source = fx.name;
    row.validate = best_ms(reps, [&] { polygon = validate_polygon(raw); });
  }
  row.n = polygon.size();
  std::size_t faces = 0;
  row.cdt = best_ms(reps, [&] { faces += bench::cgal_cdt_only(polygon); });
  Triangulation tri;
  row.triangulate = best_ms(reps, [&] { tri = triangulate_polygon(polygon); });
  Partition part;
  row.partition = best_ms(reps, [&] { part = partition_polygon(polygon.size(), tri); });
  row.pieces = static_cast<int>(part.pieces.size());
  int guards = 0;
  row.analyse = best_ms(reps, [&] {
    guards = 0;
    for (const Piece& p : part.pieces) guards += guard_count(plan_piece(polygon.vertices, p.vertices));
  });
  if (faces == 0 || guards == 0) std::cerr << "bench_scaling: " << fx.name << ": nothing computed?\n";
  return row;
}

/// The orthogonal rule on an orthogonal fixture: quadrilaterals, groups, guards and stage times.
struct OrthogonalRow {
  std::string name;
  int n = 0, quads = 0, groups = 0, guards = 0;
  double quadrilateralize = 0, group = 0, analyse = 0;
};

/// The orthogonal rule on a fixture's polygon, when it takes it.
std::optional<OrthogonalRow> measure_orthogonal(const std::string& name, const Polygon& polygon, int reps) {
  if (!orthogonal_rule_applies(polygon.vertices)) return std::nullopt;
  OrthogonalRow row;
  row.name = name;
  row.n = polygon.size();
  std::vector<std::array<int, 4>> quads;
  row.quadrilateralize = best_ms(reps, [&] { quads = quadrilateralize(polygon.vertices); });
  Partition part;
  row.group = best_ms(reps, [&] { part = group_quadrilaterals(polygon.size(), quads); });
  row.analyse = best_ms(reps, [&] {
    row.guards = 0;
    for (const Piece& p : part.pieces) row.guards += guard_count(plan_piece(polygon.vertices, p.vertices));
  });
  row.quads = static_cast<int>(quads.size());
  row.groups = static_cast<int>(part.pieces.size());
  return row;
}

/// CPU seconds of this process (all threads) since some fixed point.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The least-squares slope of log(y) against log(x).
double fitted_exponent(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double k = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

/// The --solve table: default solve against read + validate + CDT, CPU seconds, one run each.
int solve_table(int max_n, const std::string& family) {
  const std::string dir = "/tmp/guardspeed-bench-scaling-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  struct SolveRow {
    int n = 0, guards = 0;
    double cdt = 0, solve = 0, merge = 0, verify = 0;
    bool proved = false;
  };
  std::vector<SolveRow> rows;
  for (int n = 1000; n <= max_n; n *= 10) {
    const std::string path = dir + "/" + family + "-" + std::to_string(n) + ".wkt";
    SolveRow row;
    {
      const Polygon generated = family == "comb" ? random_comb_polygon(n / 4, 1) : star_polygon(n, 1);
      row.n = generated.size();
      std::ofstream out(path);
      out << polygon_wkt(generated);
    }
    std::cerr << "bench_scaling --solve: " << row.n << " vertices\n";
    double t0 = cpu_seconds();
    {
      const Polygon polygon = validate_polygon(read_polygon(path));
      if (bench::cgal_cdt_only(polygon) == 0) std::cerr << "bench_scaling: no triangles?\n";
    }
    row.cdt = cpu_seconds() - t0;
    SolveOptions options;
    options.threads = 1;
    t0 = cpu_seconds();
    {
      const Report report = solve_file(path, options);
      row.guards = report.guards_total;
      row.proved = report.proved();
      row.merge = report.timings.merge_ms / 1000;
      row.verify = report.timings.verify_ms / 1000;
    }
    row.solve = cpu_seconds() - t0;
    std::filesystem::remove(path);
    rows.push_back(row);
  }
  std::filesystem::remove_all(dir);
  std::printf("%9s %8s %6s %10s %10s %9s %9s %8s %9s\n", "n", "guards", "proved", "cdt s", "solve s", "verify s",
              "merge s", "ratio", "us/vert");
  std::vector<double> xs, ys;
  double worst = 0;
  for (const SolveRow& r : rows) {
    std::printf("%9d %8d %6s %10.3f %10.3f %9.3f %9.3f %8.1f %9.1f\n", r.n, r.guards, r.proved ? "yes" : "NO", r.cdt,
                r.solve, r.verify, r.merge, r.solve / r.cdt, 1e6 * r.solve / r.n);
    worst = std::max(worst, r.solve / r.cdt);
    if (r.n >= 10000) xs.push_back(r.n), ys.push_back(r.solve);
  }
  std::printf("%s, ", family == "comb" ? "generated combs (n/4 teeth)" : "generated stars");
  std::printf("CPU seconds, one run each, one thread; cdt = read + validate + CGAL CDT of the same WKT file; "
              "ratio = solve / cdt (goal <= 10: worst %.1f)\n", worst);
  if (xs.size() >= 2)
    std::printf("growth of the solve from 10^4: n^%.3f (goal <= 1.05)\n", fitted_exponent(xs, ys));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  guardspeed::bench::require_data("bench_scaling");
  bool quick = false, solve = false;
  int solve_max = 100000;
  std::string csv_path, family = "star";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else if (!std::strcmp(argv[i], "--solve")) {
      solve = true;
    } else if (!std::strcmp(argv[i], "--solve-max") && i + 1 < argc) {
      solve_max = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--family") && i + 1 < argc &&
               (!std::strcmp(argv[i + 1], "star") || !std::strcmp(argv[i + 1], "comb"))) {
      family = argv[++i];
    } else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc) {
      csv_path = argv[++i];
    } else {
      std::cerr << "usage: bench_scaling [--quick] [--csv FILE] | --solve [--solve-max N] [--family star|comb]\n";
      return 1;
    }
  }
  if (solve) return solve_table(std::min(solve_max, 1000000), family);
  const std::string data = GUARDSPEED_DATA_DIR;
  std::vector<Fixture> fixtures;
  for (const char* f : {"randsimple-20-1", "randsimple-60-1", "randsimple-200-1", "randsimple-500-1",
                        "randsimple-1000-1", "randsimple-2500-1", "random-20-1", "random-200-1",
                        "random-1000-1", "random-2500-1", "randvon-2000-1"})
    fixtures.push_back({std::string("agplib/") + f, data + "/agplib/" + f + ".pol", nullptr});
  std::vector<int> sizes = {1000, 10000, 100000};
  if (quick) sizes.pop_back();
  for (int n : sizes) {
    fixtures.push_back({"star-" + std::to_string(n), "", [n] { return random_star_polygon(n, 42); }});
    fixtures.push_back({"comb-" + std::to_string(n), "", [n] { return random_comb_polygon(n / 4, 42); }});
  }

  std::vector<Row> rows;
  std::vector<std::optional<OrthogonalRow>> orthogonal;  // per fixture, under the orthogonal rule
  for (const Fixture& fx : fixtures) {
    std::cerr << "bench_scaling: " << fx.name << "\n";
    const int reps = quick ? 1 : (fx.name.find("100000") != std::string::npos ? 3 : 7);
    Polygon polygon;
    rows.push_back(measure(fx, reps, polygon));
    orthogonal.push_back(measure_orthogonal(fx.name, polygon, quick ? 1 : 3));
  }

  std::printf("%-24s %7s %6s %8s %8s %8s %8s %8s %9s %9s %7s %8s\n", "fixture", "n", "pieces",
              "read", "validate", "triang", "part", "analyse", "pipeline", "cgal-cdt", "ratio",
              "us/vert");
  for (const Row& r : rows)
    std::printf("%-24s %7d %6d %8.2f %8.2f %8.2f %8.2f %8.2f %9.2f %9.2f %7.2f %8.2f\n", r.name.c_str(),
                r.n, r.pieces, r.read, r.validate, r.triangulate, r.partition, r.analyse, r.total(), r.cdt,
                r.total() / r.cdt, 1000 * r.total() / r.n);
  std::printf("times in ms, best of repetitions; ratio = pipeline / CGAL CDT alone; "
              "read = parse from file (generated polygons: none)\n");

  std::printf("\northogonal rule (model §7) on the orthogonal fixtures (at most %d vertices)\n",
              kMaxQuadrilateralizeVertices);
  std::printf("%-24s %7s %6s %6s %6s %7s %9s %8s %8s %9s %7s\n", "fixture", "n", "quads", "groups", "n_g",
              "n/4", "quadrilat", "group", "analyse", "tri+part", "ratio");
  for (std::size_t k = 0; k < fixtures.size(); ++k) {
    const auto& o = orthogonal[k];
    if (!o) continue;
    const double tri = rows[k].triangulate + rows[k].partition;
    std::printf("%-24s %7d %6d %6d %6d %7d %9.2f %8.2f %8.2f %9.2f %7.1f\n", o->name.c_str(), o->n, o->quads,
                o->groups, o->guards, o->n / 4, o->quadrilateralize, o->group, o->analyse, tri,
                (o->quadrilateralize + o->group) / tri);
  }
  std::printf("times in ms, best of repetitions; ratio = (quadrilateralize + group) / (triangulate + partition)\n");
  if (!csv_path.empty()) {
    std::ofstream csv(csv_path);
    csv << "fixture,n,pieces,read_ms,validate_ms,triangulate_ms,partition_ms,analyse_ms,pipeline_ms,cgal_cdt_ms,ratio\n";
    for (const Row& r : rows)
      csv << r.name << ',' << r.n << ',' << r.pieces << ',' << r.read << ',' << r.validate << ','
          << r.triangulate << ',' << r.partition << ',' << r.analyse << ',' << r.total() << ',' << r.cdt
          << ',' << r.total() / r.cdt << '\n';
  }
  return 0;
}
