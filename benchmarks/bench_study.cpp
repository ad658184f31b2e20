// The paper's comparison on every shared simple polygon: guards against floor(n/3), the share of
// mobile pieces, the system speed (the paper's and the verified one), what verification did,
// and the time taken. Prints a table, writes a CSV and an SVG plot of n_g against n.
//
//   bench_study [--csv FILE] [--svg FILE] [--orthogonal-csv FILE] [--sweep [--sweep-csv FILE]] [--timing] [--cover]
//
// Then, for the orthogonal ones, the orthogonal rule (model §7): convex quadrilaterals in groups of
// 2-4, n_g against floor(n/4) and against the triangle rule's n_g (own table and CSV).
//
// --timing prints only the two time ratios on randsimple-2500-1 (the proof's and the merge's).
//
// --cover prints only the fewest-guards table on the AGPLIB instances with a best known static count
// (tests/data/reference): the static cover (solve --max-speed-ratio 0), its certified lower bound,
// the mixed plan (solve --plan fewest: static guards, mobile cells, patrols) and its speed against
// the partition's own, and the time of each, one run.
//
// --sweep also starts the shadow-seeker in every piece with a mobile guard and lowers the guard's
// speed factor from 1 in steps of 0.05 until its piece's guard loses sight of it (about 4
// minutes), and prints how the breaking factors are spread.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_data.h"
#include "error.h"
#include "geometry/generate_polygon.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"
#include "merge/guard_front.h"
#include "merge/merge_cells.h"
#include "partition/quadrilateralize.h"
#include "partition/partition.h"
#include "pipeline.h"
#include "report/write_front.h"
#include "strategy/simulate.h"
#include "strategy/strategy.h"

namespace {

using namespace guardspeed;

/// One polygon's partition merged into cells: guards and proved speed ratio, greedy [0],
/// optimal [1], exhaustive [2] (-1: not run).
struct MergeRow {
  std::string file;
  int n = 0, third = 0, paper = 0, guards[3] = {-1, -1, -1}, mobile_cells[3] = {0, 0, 0}, unproved = 0, over_cap = 0;
  double paper_ratio = 0, ratio[3] = {0, 0, 0}, ms[3] = {0, 0, 0};
  int best_guards = 0;  ///< --partition-rule best: every rule's partition merged, the fewest guards
  double best_ratio = 0;
  std::string best_rule;
};

struct Row {
  std::string file;
  int n = 0, pieces = 0, guards = 0, paper_guards = 0, chvatal = 0, mobile_pieces = 0;
  int verified = 0, failed = 0, replanned = 0, unproved = 0, subcells = 0;
  double paper_ratio = 0, ratio = 0, plan_ms = 0, verify_ms = 0, total_ms = 0;
  int& mobile_count() { return mobile_pieces; }
};

/// An orthogonal polygon under the orthogonal rule, beside the triangle rule's guard count.
struct OrthogonalRow {
  std::string file;
  int n = 0, quads = 0, groups[5] = {0, 0, 0, 0, 0}, guards = 0, quarter = 0, triangle_guards = 0, third = 0;
  int mobile = 0, verified = 0, failed = 0, replanned = 0, unproved = 0, subcells = 0;
  double ratio = 0, plan_ms = 0, verify_ms = 0;
  int& mobile_count() { return mobile; }
};

/// Pieces with a mobile guard, and the proof's verdicts, of one report (`verified` counts the
/// proved pieces).
template <class R>
void count_verdicts(const Report& r, R& row) {
  row.mobile_count() = 0;
  for (const auto& m : r.mobile) row.mobile_count() += !m.empty();
  row.verified = r.count(VerifyStatus::kProved);
  row.failed = r.count(VerifyStatus::kFailed);
  row.unproved = r.count(VerifyStatus::kUnproved);
  row.replanned = r.replanned();
  row.subcells = 0;
  for (const PieceVerification& v : r.verification) row.subcells += v.check.subcells;
}

/// Every file under the shared polygon folders but the holed ones, sorted.
std::vector<std::string> shared_files() {
  std::vector<std::string> out;
  const std::filesystem::path root(GUARDSPEED_DATA_DIR);
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = std::filesystem::relative(e.path(), root).string();
    if (rel.rfind("with_holes/", 0) == 0 || rel.find('/') == std::string::npos) continue;  // SOURCES.md etc.
    if (!format_from_extension(rel)) continue;  // a folder's LICENSE, notes
    out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

/// n_g against n, log-log, with the floor(n/3) line.
void write_plot(const std::vector<Row>& rows, std::ostream& out) {
  const double W = 720, H = 480, L = 70, R = 20, T = 30, B = 60;
  double nmax = 10, gmax = 10;
  for (const Row& r : rows) {
    nmax = std::max(nmax, static_cast<double>(r.n));
    gmax = std::max(gmax, static_cast<double>(std::max(r.guards, r.chvatal)));
  }
  const double lx0 = std::log10(5), lx1 = std::log10(nmax * 1.5), ly0 = std::log10(0.8), ly1 = std::log10(gmax * 1.5);
  auto X = [&](double n) { return L + (std::log10(n) - lx0) / (lx1 - lx0) * (W - L - R); };
  auto Y = [&](double g) { return H - B - (std::log10(g) - ly0) / (ly1 - ly0) * (H - T - B); };
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << W / 2 << "\" y=\"20\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"15\">"
      << "guards n_g against vertices n (shared polygons, verified plans), log-log</text>\n";
  for (double d = 1; d <= nmax * 1.5; d *= 10)
    for (int m = 1; m < 10; ++m) {
      const double v = d * m;
      if (v < 5 || v > nmax * 1.5) continue;
      out << "<line x1=\"" << fmt(X(v)) << "\" y1=\"" << T << "\" x2=\"" << fmt(X(v)) << "\" y2=\"" << H - B
          << "\" stroke=\"#eee\"/>\n";
      if (m == 1)
        out << "<text x=\"" << fmt(X(v)) << "\" y=\"" << H - B + 18
            << "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"12\">" << v << "</text>\n";
    }
  for (double d = 1; d <= gmax * 1.5; d *= 10)
    for (int m = 1; m < 10; ++m) {
      const double v = d * m;
      if (v < 0.8 || v > gmax * 1.5) continue;
      out << "<line x1=\"" << L << "\" y1=\"" << fmt(Y(v)) << "\" x2=\"" << W - R << "\" y2=\"" << fmt(Y(v))
          << "\" stroke=\"#eee\"/>\n";
      if (m == 1)
        out << "<text x=\"" << L - 8 << "\" y=\"" << fmt(Y(v) + 4)
            << "\" text-anchor=\"end\" font-family=\"sans-serif\" font-size=\"12\">" << v << "</text>\n";
    }
  out << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\"" << H - T - B
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
  // floor(n/3), drawn as the step function it is.
  std::string line;
  for (double n = 5; n <= nmax * 1.5; n *= 1.01) {
    const double g = std::max(1.0, std::floor(n / 3));
    line += fmt(X(n)) + "," + fmt(Y(g)) + " ";
  }
  out << "<polyline points=\"" << line << "\" fill=\"none\" stroke=\"#c03030\" stroke-width=\"1.5\"/>\n";
  for (const Row& r : rows)
    out << "<circle cx=\"" << fmt(X(r.n)) << "\" cy=\"" << fmt(Y(std::max(1, r.guards))) << "\" r=\"4\" fill=\""
        << (r.replanned ? "#e08a00" : "#1f5fbf") << "\" fill-opacity=\"0.8\"><title>" << r.file << ": n = " << r.n
        << ", n_g = " << r.guards << "</title></circle>\n";
  out << "<text x=\"" << (W + L) / 2 << "\" y=\"" << H - 20
      << "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"13\">n (vertices)</text>\n"
      << "<text x=\"18\" y=\"" << (H - B + T) / 2 << "\" transform=\"rotate(-90 18 " << (H - B + T) / 2
      << ")\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"13\">n_g (guards)</text>\n"
      << "<text x=\"" << L + 10 << "\" y=\"" << T + 18 << "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#c03030\">"
      << "floor(n/3)</text>\n"
      << "<text x=\"" << L + 10 << "\" y=\"" << T + 34 << "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#1f5fbf\">"
      << "n_g, every piece verified as planned</text>\n"
      << "<text x=\"" << L + 10 << "\" y=\"" << T + 50 << "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#e08a00\">"
      << "n_g, some pieces re-planned</text>\n"
      << "</svg>\n";
}

/// The proof's and the merge's cost on the largest plan: solve each way, alternating, in this run
/// (this machine's speed drifts by 20% and more between runs, and in bursts within one): the best
/// of fifteen solves each, and the median of the fifteen ratios of back-to-back pairs.
void print_timings() {
  const std::string big = std::string(GUARDSPEED_DATA_DIR) + "/agplib/randsimple-2500-1.pol";
  struct Timing {
    double best[2] = {1e300, 1e300};
    double median_ratio = 0;
  };
  const auto time_pair = [&big](const SolveOptions& a, const SolveOptions& b) {
    Timing t;
    std::vector<double> ratios;
    for (int rep = 0; rep < 15; ++rep) {
      double ms[2];
      for (int k = 0; k < 2; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        (void)solve_file(big, k == 0 ? a : b);
        ms[k] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        t.best[k] = std::min(t.best[k], ms[k]);
      }
      ratios.push_back(ms[0] / ms[1]);
    }
    std::sort(ratios.begin(), ratios.end());
    t.median_ratio = ratios[ratios.size() / 2];
    return t;
  };
  SolveOptions skip, proof, unmerged;
  skip.verify = false;
  proof.merge = MergeMethod::kNone;  // the proof alone; merging is timed next
  unmerged.merge = MergeMethod::kNone;
  const Timing v = time_pair(proof, skip);
  std::printf("\nagplib/randsimple-2500-1.pol: solve %.1f ms with the proof (and re-planning), %.1f ms with "
              "--no-verify (best of 15): %.2fx, median of 15 pairs %.2fx (goal <= 10x)\n",
              v.best[0], v.best[1], v.best[0] / v.best[1], v.median_ratio);
  const Timing m = time_pair(SolveOptions{}, unmerged);
  std::printf("agplib/randsimple-2500-1.pol: solve %.1f ms merged (default), %.1f ms with --no-merge (best of 15): "
              "%.2fx, median of 15 pairs %.2fx (goal <= 3x)\n",
              m.best[0], m.best[1], m.best[0] / m.best[1], m.median_ratio);
}

}  // namespace

/// The fewest-guards table (--cover): static cover and mixed plan against the best known counts.
int print_cover_table() {
  using namespace guardspeed;
  const std::filesystem::path data(GUARDSPEED_DATA_DIR);
  std::ifstream tsv(data.parent_path() / "reference" / "agplib_best_known_guards.tsv");
  std::string line;
  std::getline(tsv, line);
  std::printf("%-34s %6s %5s %6s %6s %7s %6s %7s %8s %8s %8s %8s\n", "instance", "n", "best", "static", "lower",
              "static s", "mixed", "patrols", "V/Ve", "part V/Ve", "mixed s", "ratio");
  int sum_best = 0, sum_static = 0, sum_lower = 0, sum_mixed = 0;
  while (std::getline(tsv, line)) {
    std::istringstream in(line);
    std::string name;
    int n = 0, best = 0;
    if (!(in >> name >> n >> best)) continue;
    std::filesystem::path path = data / "agplib" / (name + ".pol");
    if (!std::filesystem::exists(path)) path = data / "with_holes" / (name + ".pol");
    SolveOptions all_static, fewest;
    all_static.max_speed_ratio = 0;
    fewest.plan = PlanChoice::kFewest;
    auto t0 = std::chrono::steady_clock::now();
    const Report s = solve_file(path.string(), all_static);
    const double static_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t0 = std::chrono::steady_clock::now();
    const Report m = solve_file(path.string(), fewest);
    const double mixed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int lower = s.static_cover ? s.static_cover->lower_bound() : 0;
    std::printf("%-34s %6d %5d %6d %6d %7.2f %6d %7d %8.4f %8.4f %8.2f %8.3f%s%s\n", name.c_str(), n, best, s.guards_total,
                lower, static_s, m.guards_total, m.cover_patrols(), m.speed_ratio, m.partition_speed_ratio, mixed_s,
                static_cast<double>(m.guards_total) / best, s.proved() && m.proved() ? "" : "  NOT PROVED",
                m.speed_ratio > m.partition_speed_ratio ? "  ABOVE THE PARTITION'S SPEED" : "");
    std::fflush(stdout);
    sum_best += best, sum_static += s.guards_total, sum_lower += lower, sum_mixed += m.guards_total;
  }
  if (sum_best == 0) return 1;
  std::printf("summed: best known static %d; static cover %d (%.4fx), lower bound %d; mixed plan (--plan fewest) %d "
              "(%.4fx)\n",
              sum_best, sum_static, static_cast<double>(sum_static) / sum_best, sum_lower, sum_mixed,
              static_cast<double>(sum_mixed) / sum_best);
  return 0;
}

int main(int argc, char** argv) {
  guardspeed::bench::require_data("bench_study");
  std::string csv_path = "benchmarks/study.csv", svg_path = "benchmarks/study.svg",
              sweep_path = "benchmarks/study_sweep.csv", orthogonal_path = "benchmarks/study_orthogonal.csv";
  bool sweep = false, timing_only = false, cover_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--csv" && i + 1 < argc) csv_path = argv[++i];
    else if (a == "--svg" && i + 1 < argc) svg_path = argv[++i];
    else if (a == "--sweep-csv" && i + 1 < argc) sweep_path = argv[++i];
    else if (a == "--orthogonal-csv" && i + 1 < argc) orthogonal_path = argv[++i];
    else if (a == "--sweep") sweep = true;
    else if (a == "--timing") timing_only = true;
    else if (a == "--cover") cover_only = true;
    else {
      std::cerr << "usage: bench_study [--csv FILE] [--svg FILE] [--orthogonal-csv FILE] [--sweep [--sweep-csv FILE]] "
                   "[--timing] [--cover]\n";
      return 1;
    }
  }
  if (timing_only) {  // the two time ratios alone
    print_timings();
    return 0;
  }
  if (cover_only) return print_cover_table();
  std::ofstream sweep_csv;
  if (sweep) {
    sweep_csv.open(sweep_path);
    sweep_csv << "file,piece,speed_ratio,tracked_at_one,breaks_at,first_loss_time\n";
  }
  std::vector<double> breaks;  // per swept piece
  int lost_at_one = 0;
  std::vector<Row> rows;
  std::vector<MergeRow> merges;
  std::vector<OrthogonalRow> orthogonal;
  std::vector<std::string> orthogonal_skipped;
  for (const std::string& f : shared_files()) {
    std::cerr << "bench_study: " << f << "\n";
    const auto t0 = std::chrono::steady_clock::now();
    SolveOptions partition_only;
    partition_only.merge = MergeMethod::kNone;
    const Report r = solve_file(std::string(GUARDSPEED_DATA_DIR) + "/" + f, partition_only);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    {  // The same plan merged into cells: greedy, optimal, and exhaustive where small.
      MergeRow mr;
      mr.file = f;
      mr.n = r.polygon.size();
      mr.third = r.chvatal_bound;
      mr.paper = r.guards_total;
      mr.paper_ratio = r.speed_ratio;
      for (const MergeMethod method : {MergeMethod::kGreedy, MergeMethod::kOptimal, MergeMethod::kExhaustive}) {
        if (method == MergeMethod::kExhaustive && (mr.n > 60 || r.plans.size() > 16)) continue;
        Report q = r;
        SolveOptions o;
        o.merge = method;
        const auto m0 = std::chrono::steady_clock::now();
        merge_report(q, o);
        const double mms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - m0).count();
        const int i = method == MergeMethod::kGreedy ? 0 : method == MergeMethod::kOptimal ? 1 : 2;
        mr.guards[i] = q.guards_total;
        mr.ratio[i] = q.speed_ratio;
        mr.ms[i] = mms;
        for (const MergedCell& c : q.cells) {
          mr.unproved += !c.check.ok();
          mr.over_cap += c.speed_ratio > q.speed_cap;
          mr.mobile_cells[i] += c.merged() && c.guards.size() == 1 && c.guards[0].kind == GuardKind::kMobile;
        }
      }
      SolveOptions best;
      best.best_rule = true;
      const Report b = solve_polygon(r.polygon, best);
      mr.best_guards = b.guards_total;
      mr.best_ratio = b.speed_ratio;
      mr.best_rule = partition_rule_name(b.rule);
      for (const MergedCell& c : b.cells) {
        mr.unproved += !c.check.ok();
        mr.over_cap += c.speed_ratio > b.speed_cap;
      }
      merges.push_back(mr);
    }
    Row row;
    row.file = f;
    row.n = r.polygon.size();
    row.pieces = static_cast<int>(r.plans.size());
    row.guards = r.guards_total;
    row.paper_guards = r.paper_guards_total;
    row.chvatal = r.chvatal_bound;
    count_verdicts(r, row);
    row.paper_ratio = r.paper_speed_ratio;
    row.ratio = r.speed_ratio;
    row.plan_ms = r.timings.read_ms + r.timings.triangulate_ms + r.timings.partition_ms + r.timings.analyse_ms +
                  r.timings.plan_ms;
    row.verify_ms = r.timings.verify_ms;
    row.total_ms = ms;
    rows.push_back(row);
    if (is_orthogonal(r.polygon.vertices)) {
      SolveOptions o;
      o.rule = PartitionRule::kOrthogonal;
      o.merge = MergeMethod::kNone;  // the paper's groups, against the triangle rule's pieces
      try {
        const Report q = solve_polygon(r.polygon, o);
        OrthogonalRow x;
        x.file = f;
        x.n = row.n;
        x.quads = static_cast<int>(q.quadrilaterals.size());
        for (const Piece& p : q.partition.pieces) ++x.groups[std::min<std::size_t>(4, p.triangles.size() / 2)];
        x.guards = q.guards_total;
        x.quarter = q.orthogonal_bound;
        x.triangle_guards = row.guards;
        x.third = row.chvatal;
        count_verdicts(q, x);
        x.ratio = q.speed_ratio;
        x.plan_ms = q.timings.triangulate_ms + q.timings.partition_ms + q.timings.analyse_ms + q.timings.plan_ms;
        x.verify_ms = q.timings.verify_ms;
        orthogonal.push_back(x);
      } catch (const Error& e) {
        orthogonal_skipped.push_back(f + ": " + e.what());
      }
    }
    if (!sweep) continue;
    const PolygonStrategy strategy = report_strategy(r);
    for (int i = 0; i < strategy.size(); ++i) {
      const GuardCell& c = strategy.cell(i).cell();
      if (c.kind != GuardKind::kMobile) continue;
      SimulationOptions o;
      o.model = IntruderModel::kShadowSeeker;
      o.steps = 400;
      const SweepResult sw = sweep_cell(strategy, r.evader_speed, i, o);
      breaks.push_back(sw.breaks_at);
      lost_at_one += sw.tracked_at_one < 1;
      sweep_csv << f << "," << c.piece << "," << c.speed_ratio << "," << sw.tracked_at_one << "," << sw.breaks_at << ","
                << sw.first_loss_time << "\n";
    }
  }
  std::filesystem::create_directories(std::filesystem::path(csv_path).parent_path().empty()
                                          ? "."
                                          : std::filesystem::path(csv_path).parent_path());
  std::ofstream csv(csv_path);
  csv << "file,n,pieces,guards,paper_guards,floor_n_3,mobile_pieces,mobile_share,paper_speed_ratio,speed_ratio,"
         "proved,failed,unproved,replanned,subcells,plan_ms,verify_ms,total_ms\n";
  std::printf("%-44s %6s %6s %5s %5s %9s %7s %10s %10s %4s %4s %4s %4s %7s %9s %9s %7s\n", "polygon", "n", "pieces",
              "n_g", "paper", "floor(n/3)", "mobile", "paper V/Ve", "V/Ve", "prov", "fail", "unpr", "repl", "subcell",
              "plan ms", "prove ms", "ratio");
  int total_guards = 0, total_bound = 0, total_pieces = 0, total_mobile = 0, total_v = 0, total_f = 0, total_r = 0;
  int total_u = 0, total_sub = 0;
  double total_plan = 0, total_verify = 0;
  int below = 0;
  for (const Row& r : rows) {
    const double share = r.pieces ? static_cast<double>(r.mobile_pieces) / r.pieces : 0;
    csv << r.file << "," << r.n << "," << r.pieces << "," << r.guards << "," << r.paper_guards << "," << r.chvatal << ","
        << r.mobile_pieces << "," << share << "," << r.paper_ratio << "," << r.ratio << "," << r.verified << ","
        << r.failed << "," << r.unproved << "," << r.replanned << "," << r.subcells << "," << r.plan_ms << ","
        << r.verify_ms << "," << r.total_ms << "\n";
    std::printf("%-44s %6d %6d %5d %5d %9d %6.1f%% %10.4f %10.4f %4d %4d %4d %4d %7d %9.1f %9.1f %7.2f\n",
                r.file.c_str(), r.n, r.pieces, r.guards, r.paper_guards, r.chvatal, 100 * share, r.paper_ratio, r.ratio,
                r.verified, r.failed, r.unproved, r.replanned, r.subcells, r.plan_ms, r.verify_ms,
                r.plan_ms > 0 ? r.verify_ms / r.plan_ms : 0.0);
    total_u += r.unproved;
    total_sub += r.subcells;
    total_guards += r.guards;
    total_bound += r.chvatal;
    total_pieces += r.pieces;
    total_mobile += r.mobile_pieces;
    total_v += r.verified;
    total_f += r.failed;
    total_r += r.replanned;
    total_plan += r.plan_ms;
    total_verify += r.verify_ms;
    below += r.guards < r.chvatal;
  }
  std::printf("%d polygons: n_g < floor(n/3) on %d; sum n_g %d vs sum floor(n/3) %d (ratio %.3f); %d of %d pieces "
              "mobile (%.1f%%); pieces proved %d, failed %d, unproved %d, re-planned %d, %d proof sub-cells; plan "
              "%.0f ms, prove %.0f ms (proof/plan %.2fx)\n",
              static_cast<int>(rows.size()), below, total_guards, total_bound,
              total_bound ? static_cast<double>(total_guards) / total_bound : 0.0, total_mobile, total_pieces,
              total_pieces ? 100.0 * total_mobile / total_pieces : 0.0, total_v, total_f, total_u, total_r, total_sub,
              total_plan, total_verify, total_plan > 0 ? total_verify / total_plan : 0.0);

  std::ofstream ocsv(orthogonal_path);
  ocsv << "file,n,quadrilaterals,groups_2,groups_3,groups_4,leftover,guards,floor_n_4,triangle_rule_guards,floor_n_3,"
          "mobile_pieces,speed_ratio,proved,failed,replanned,plan_ms,verify_ms\n";
  std::printf("\northogonal rule (model §7): convex quadrilaterals in groups of 2-4, one guard each\n");
  std::printf("%-40s %5s %5s %4s %4s %4s %3s %5s %10s %9s %10s %6s %8s %4s %4s %4s %8s %9s\n", "polygon", "n", "quads",
              "n_2", "n_3", "n_4", "k'", "n_g", "floor(n/4)", "n_g tri", "floor(n/3)", "mobile", "V/Ve", "prov", "fail",
              "repl", "plan ms", "verify ms");
  int o_below = 0, o_guards = 0, o_quarter = 0, o_tri = 0, o_fewer = 0;
  for (const OrthogonalRow& x : orthogonal) {
    std::printf("%-40s %5d %5d %4d %4d %4d %3d %5d %10d %9d %10d %6d %8.4f %4d %4d %4d %8.1f %9.1f\n", x.file.c_str(),
                x.n, x.quads, x.groups[2], x.groups[3], x.groups[4], x.groups[1], x.guards, x.quarter,
                x.triangle_guards, x.third, x.mobile, x.ratio, x.verified, x.failed, x.replanned, x.plan_ms,
                x.verify_ms);
    ocsv << x.file << ',' << x.n << ',' << x.quads << ',' << x.groups[2] << ',' << x.groups[3] << ',' << x.groups[4]
         << ',' << x.groups[1] << ',' << x.guards << ',' << x.quarter << ',' << x.triangle_guards << ',' << x.third
         << ',' << x.mobile << ',' << x.ratio << ',' << x.verified << ',' << x.failed << ',' << x.replanned << ','
         << x.plan_ms << ',' << x.verify_ms << '\n';
    o_below += x.guards < x.quarter;
    o_fewer += x.guards < x.triangle_guards;
    o_guards += x.guards;
    o_quarter += x.quarter;
    o_tri += x.triangle_guards;
  }
  std::printf("%zu orthogonal polygons: n_g < floor(n/4) on %d; fewer guards than the triangle rule on %d; sum n_g %d "
              "vs sum floor(n/4) %d (ratio %.3f) and the triangle rule's %d (ratio %.3f)\n",
              orthogonal.size(), o_below, o_fewer, o_guards, o_quarter,
              o_quarter ? static_cast<double>(o_guards) / o_quarter : 0.0, o_tri,
              o_tri ? static_cast<double>(o_guards) / o_tri : 0.0);
  for (const std::string& why : orthogonal_skipped) std::printf("  not under the orthogonal rule: %s\n", why.c_str());
  if (sweep) {
    int bins[5] = {0, 0, 0, 0, 0};  // 0.95 | 0.80-0.90 | 0.50-0.75 | 0.05-0.45 | never
    for (double b : breaks) ++bins[b >= 0.95 ? 0 : b >= 0.8 ? 1 : b >= 0.5 ? 2 : b > 0 ? 3 : 4];
    std::vector<double> hit;
    for (double b : breaks)
      if (b > 0) hit.push_back(b);
    std::sort(hit.begin(), hit.end());
    std::printf("\nshadow-seeker sweep over %zu mobile pieces: lost at factor 1 by its piece's guard in %d; tracking "
                "first breaks at 0.95 in %d, 0.80-0.90 in %d, 0.50-0.75 in %d, 0.05-0.45 in %d, never (down to "
                "0.05) in %d; median breaking factor %.2f\n",
                breaks.size(), lost_at_one, bins[0], bins[1], bins[2], bins[3], bins[4],
                hit.empty() ? 0.0 : hit[hit.size() / 2]);
  }
  std::printf("\nmerged cells (merge_cells): the partition's pieces merged where one proved guard holds the union, "
              "speed capped at the partition's own system ratio\n");
  std::printf("%-44s %6s %9s %6s %8s %6s %8s %6s %8s %5s %7s %9s %5s %8s %s\n", "polygon", "n", "floor(n/3)", "paper",
              "V/Ve", "greedy", "V/Ve", "optim", "V/Ve", "exh", "mobile", "merge ms", "best", "V/Ve", "rule");
  long sum_paper = 0, sum_greedy = 0, sum_opt = 0, sum_third = 0, exh_cmp = 0, exh_equal = 0, unproved = 0, over = 0;
  long sum_best = 0;
  std::ofstream mcsv(std::filesystem::path(csv_path).replace_filename("study_merge.csv"));
  mcsv << "file,n,floor_n_3,paper_guards,paper_speed_ratio,greedy_guards,greedy_speed_ratio,optimal_guards,"
          "optimal_speed_ratio,exhaustive_guards,optimal_mobile_cells,optimal_merge_ms,best_rule_guards,"
          "best_rule_speed_ratio,best_rule\n";
  for (const MergeRow& m : merges) {
    std::printf("%-44s %6d %9d %6d %8.4f %6d %8.4f %6d %8.4f %5s %7d %9.1f %5d %8.4f %s\n", m.file.c_str(), m.n, m.third,
                m.paper, m.paper_ratio, m.guards[0], m.ratio[0], m.guards[1], m.ratio[1],
                m.guards[2] < 0 ? "-" : std::to_string(m.guards[2]).c_str(), m.mobile_cells[1], m.ms[1], m.best_guards,
                m.best_ratio, m.best_rule.c_str());
    mcsv << m.file << ',' << m.n << ',' << m.third << ',' << m.paper << ',' << m.paper_ratio << ',' << m.guards[0] << ','
         << m.ratio[0] << ',' << m.guards[1] << ',' << m.ratio[1] << ',' << m.guards[2] << ',' << m.mobile_cells[1]
         << ',' << m.ms[1] << ',' << m.best_guards << ',' << m.best_ratio << ',' << m.best_rule << '\n';
    sum_paper += m.paper, sum_greedy += m.guards[0], sum_opt += m.guards[1], sum_third += m.third;
    sum_best += m.best_guards;
    if (m.guards[2] >= 0) ++exh_cmp, exh_equal += m.guards[2] == m.guards[1];
    unproved += m.unproved;
    over += m.over_cap;
  }
  std::printf("%zu polygons: guards summed: paper %ld, greedy %ld (%.3f of paper), optimal %ld (%.3f of paper; "
              "floor(n/3) summed %ld); optimal = exhaustive on %ld of %ld small plans; cells not proved %ld, "
              "above the cap %ld\n",
              merges.size(), sum_paper, sum_greedy, sum_paper ? static_cast<double>(sum_greedy) / sum_paper : 0.0,
              sum_opt, sum_paper ? static_cast<double>(sum_opt) / sum_paper : 0.0, sum_third, exh_equal, exh_cmp,
              unproved, over);
  std::printf("  --partition-rule best (every rule's partition, each merged; the fewest guards, then the lowest "
              "speed): %ld guards (%.3f of paper)\n",
              sum_best, sum_paper ? static_cast<double>(sum_best) / sum_paper : 0.0);

  // Floor plans with holes (docs/holes.md): the shared ones, and generated pillared rooms and
  // corridor loops.
  {
    std::printf("\nfloor plans with holes (docs/holes.md): pieces of the cut polygon, static guards on loops round holes\n");
    std::printf("%-44s %5s %4s %7s %6s %6s %6s %6s %7s %7s %9s %8s %8s\n", "polygon", "n", "h", "pieces", "loops",
                "static", "split", "part.", "merged", "f(n+2h)", "f(n+h)", "V/Ve", "ms");
    std::vector<std::pair<std::string, Polygon>> plans;
    std::vector<std::string> holed;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(GUARDSPEED_DATA_DIR) / "with_holes"))
      if (e.is_regular_file() && format_from_extension(e.path().string())) holed.push_back(e.path().filename().string());
    std::sort(holed.begin(), holed.end());
    for (const std::string& f : holed) {
      Polygon p = validate_polygon(read_polygon(std::string(GUARDSPEED_DATA_DIR) + "/with_holes/" + f));
      plans.emplace_back("with_holes/" + f, std::move(p));
    }
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      for (int pillars : {1, 3, 7})
        plans.emplace_back("", random_pillared_room(pillars, static_cast<int>(seed % 4), seed));
      for (int pillars : {0, 2}) plans.emplace_back("", random_corridor_loop(static_cast<int>(2 + seed % 3), pillars, seed));
    }
    int generated = 0, at_bound = 0, not_proved = 0;
    long sum_merged = 0, sum_bound = 0;
    for (auto& [name, polygon] : plans) {
      const std::string label = name.empty() ? polygon.source : name;
      const auto t0 = std::chrono::steady_clock::now();
      const Report r = solve_polygon(polygon, {});
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const long loops = std::count(r.loop_pieces.begin(), r.loop_pieces.end(), 1);
      not_proved += !r.proved();
      if (name.empty()) {
        ++generated;
        at_bound += r.guards_total >= r.holes_cut_bound;
        sum_merged += r.guards_total, sum_bound += r.holes_cut_bound;
        continue;
      }
      std::printf("%-44s %5d %4d %7zu %6ld %6d %6d %6d %7d %7d %9d %8.4f %8.1f %s\n", label.c_str(), r.input_vertices,
                  r.holes, r.partition.pieces.size(), loops, r.loop_static_pieces, r.wrap_splits,
                  r.partition_guards_total, r.guards_total, r.holes_cut_bound, r.holes_static_bound, r.speed_ratio, ms,
                  r.proved() ? "proved" : "NOT PROVED");
    }
    std::printf("%d generated plans (pillared rooms, corridor loops): merged guards summed %ld against floor((n+2h)/3) "
                "summed %ld; at the bound %d; not proved %d (shared and generated)\n",
                generated, sum_merged, sum_bound, at_bound, not_proved);
  }

  // The guards-versus-speed front on five polygons of 200-2500 vertices (guard_front).
  {
    std::printf("\nguards against proved V_g*/V_e (the front; each point is solve --max-speed-ratio R)\n");
    std::ofstream fcsv(std::filesystem::path(csv_path).replace_filename("study_front.csv"));
    fcsv << "file,max_speed_ratio,guards,speed_ratio,mobile_guards,partition_guards,partition_speed_ratio\n";
    for (const char* name : {"agplib/randsimple-200-1.pol", "agplib/randsimple-500-1.pol",
                             "office_like/simple_600_1.graphml.xz", "agplib/randsimple-1000-1.pol",
                             "agplib/randsimple-2500-1.pol"}) {
      SolveOptions o;
      o.merge = MergeMethod::kNone;
      const std::string path = std::string(GUARDSPEED_DATA_DIR) + "/" + name;
      if (!std::filesystem::exists(path)) continue;
      const Report r = solve_file(path, o);
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<FrontPoint> front = guard_speed_front(r, SolveOptions{});
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%s (n = %d; partition %d guards at %.4f; %.0f ms):", name, r.polygon.size(), r.guards_total,
                  r.speed_ratio, ms);
      for (const FrontPoint& p : front) {
        std::printf("  %d @ %.4f", p.guards, p.speed_ratio);
        fcsv << name << ',' << p.cap << ',' << p.guards << ',' << p.speed_ratio << ',' << p.mobile << ','
             << r.guards_total << ',' << r.speed_ratio << '\n';
      }
      std::printf("\n");
      std::ofstream fsvg(std::filesystem::path(csv_path).replace_filename(
          std::string("study_front_") + std::filesystem::path(name).stem().string() + ".svg"));
      write_front_svg(name, front, r.guards_total, r.speed_ratio, fsvg);
    }
  }

  print_timings();
  std::ofstream svg(svg_path);
  write_plot(rows, svg);
  std::cerr << "bench_study: wrote " << csv_path << ", " << orthogonal_path << " and " << svg_path << "\n";
  return 0;
}
