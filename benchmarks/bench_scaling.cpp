// bench_scaling: time of each stage (read, validate, triangulate, partition, analyse) on the
// shared AGPLIB polygons (20 to 2500 vertices) and on generated polygons up to 100,000 vertices,
// against CGAL's constrained triangulation alone, all measured in this one run. Then the
// orthogonal rule (model §7) on the orthogonal ones up to its 5000-vertex cap: quadrilateralize,
// group, analyse, against the triangle rule's triangulate + partition.
//
// usage: bench_scaling [--quick] [--csv FILE]
//   --quick   fewer repetitions and no 100,000-vertex fixtures (a smoke run)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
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

}  // namespace

int main(int argc, char** argv) {
  guardspeed::bench::require_data("bench_scaling");
  bool quick = false;
  std::string csv_path;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc) {
      csv_path = argv[++i];
    } else {
      std::cerr << "usage: bench_scaling [--quick] [--csv FILE]\n";
      return 1;
    }
  }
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
