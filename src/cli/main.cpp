// guardspeed command line: the only place that prints and exits.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <thread>
#include <unistd.h>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <iostream>

#include "batch.h"
#include "error.h"
#include "geometry/exact_geometry.h"
#include "io/read_polygon.h"
#include "io/sha256.h"
#include "io/validate_polygon.h"
#include "merge/guard_front.h"
#include "merge/merge_cells.h"
#include "partition/partition.h"
#include "partition/quadrilateralize.h"
#include "pipeline.h"
#include "report/output_files.h"
#include "report/write_animation.h"
#include "report/write_certificate.h"
#include "report/write_front.h"
#include "report/write_geojson.h"
#include "report/write_gpkg.h"
#include "report/write_json.h"
#include "report/write_plans.h"
#include "geometry/generate_polygon.h"
#include "report/write_html.h"
#include "report/write_svg.h"
#include "strategy/plan_guards.h"
#include "strategy/simulate.h"
#include "strategy/strategy.h"
#include "stop.h"
#include "version.h"

namespace {

using namespace guardspeed;

constexpr int kExitBadInput = 1;
constexpr int kExitUnverified = 2;
constexpr int kExitInternal = 3;
constexpr int kExitTimeLimit = 4;

/// Standard input, whole (it needs --format; at most 512 MiB are read).
std::string read_stdin(const SolveOptions& options) {
  if (!options.format) throw Error("<stdin>: reading the floor plan from standard input needs --format");
  std::string text;
  char buffer[1 << 16];
  while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(std::cin.gcount()));
    if (text.size() > kMaxInputBytes) throw Error("<stdin>: input is larger than 512 MiB");
  }
  return text;
}

/// Solves FILE, or standard input for "-".
Report solve_input(const std::string& file, const SolveOptions& options, const ProgressFn& progress) {
  if (file != "-") return solve_file(file, options, progress);
  const std::string text = read_stdin(options);
  std::vector<RawPolygon> raws = parse_plans_text(text, *options.format, "<stdin>", options.input);
  if (raws.size() != 1) throw Error(many_plans_message("<stdin>", raws));
  RawPolygon raw = std::move(raws[0]);
  raw.sha256 = sha256_hex(text);
  Polygon polygon = validate_polygon(std::move(raw), options.max_coordinate_bits);
  Report r = solve_polygon(std::move(polygon), options, progress);
  r.path = "<stdin>";
  r.format = *options.format;
  return r;
}

/// Every plan of FILE (or standard input): one report each.
std::vector<Report> solve_input_plans(const std::string& file, const SolveOptions& options, const ProgressFn& progress) {
  if (file != "-") return solve_file_plans(file, options, progress);
  const std::string text = read_stdin(options);
  std::vector<RawPolygon> raws = parse_plans_text(text, *options.format, "<stdin>", options.input);
  const std::string digest = sha256_hex(text);
  std::vector<Polygon> polygons;
  for (RawPolygon& raw : raws) {
    raw.sha256 = digest;
    polygons.push_back(validate_polygon(std::move(raw), options.max_coordinate_bits));
  }
  std::vector<Report> reports;
  for (Polygon& polygon : polygons) {
    reports.push_back(solve_polygon(std::move(polygon), options, progress));
    reports.back().path = "<stdin>";
    reports.back().format = *options.format;
  }
  return reports;
}

/// A proved speed, printed rounded up at the stream's precision: the printed number is never
/// below the bound it stands for (glibc's conversions honour the rounding mode).
struct Up {
  double value;
};
std::ostream& operator<<(std::ostream& out, Up u) {
  const int mode = std::fegetround();
  std::fesetround(FE_UPWARD);
  out << u.value;
  std::fesetround(mode);
  return out;
}

/// A proved speed with 6 decimals, rounded up (for the tables).
std::string fixed_up(double value) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(6) << Up{value};
  return out.str();
}

/// The run's outputs, opened before any work (main) and renamed over their targets at the end.
OutputFiles* g_outputs = nullptr;

/// Writes the output `path` ("-": stdout) whole, to be renamed over its target by commit_outputs.
template <class Writer>
void write_output(const std::string& path, Writer&& writer) {
  g_outputs->write(path, writer);
}

/// Set once the run's outputs are in place, or its end is being reported: the time limit's
/// watchdog then leaves the process alone.
std::atomic<bool> g_finished{false};

void commit_outputs() { g_outputs->commit(&g_finished); }

std::unique_ptr<StopToken> g_stop;
std::unique_ptr<StopScope> g_stop_scope;

/// The time limit: the run checks it at stage boundaries and in its long loops (TimeLimitError);
/// a watchdog ends the process 0.3 s after the limit if the run is inside one long step (a CGAL
/// triangulation, an integer program), removing any temporary output first. The outputs are
/// either all renamed into place or none is.
void start_time_limit(double seconds) {
  if (!(seconds > 0)) return;
  g_stop = std::make_unique<StopToken>(seconds);
  g_stop_scope = std::make_unique<StopScope>(g_stop.get());
  const auto wake = g_stop->deadline() + std::chrono::milliseconds(300);
  const StopToken* token = g_stop.get();
  std::thread([wake, token] {
    std::this_thread::sleep_until(wake);
    if (g_finished) return;
    const std::lock_guard<std::mutex> lock(output_commit_mutex());
    if (g_finished.exchange(true)) return;
    remove_pending_output_files();
    std::ostringstream seconds;
    seconds << token->limit_seconds();
    const std::string line = "guardspeed: error: time limit of " + seconds.str() + " s reached while " +
                             one_line(token->stage()) + "; nothing was written (exit 4)\n";
    (void)!::write(2, line.data(), line.size());
    ::_exit(kExitTimeLimit);
  }).detach();
}

void print_verdict_line(const Report& r, std::ostream& out) {
  const int proved = r.count(VerifyStatus::kProved), failed = r.count(VerifyStatus::kFailed);
  const int unproved = r.count(VerifyStatus::kUnproved), replanned = r.replanned();
  if (r.count(VerifyStatus::kSkipped) == static_cast<int>(r.plans.size())) {
    out << "  verification: skipped (--no-verify): V_g* is the paper's value, not checked (exit 2)\n";
    return;
  }
  int subcells = 0;
  for (const PieceVerification& v : r.verification) subcells += v.check.subcells;
  out << "  verification: " << proved << " of " << r.plans.size() << " pieces proved (" << replanned
      << " re-planned), " << failed << " failed, " << unproved << " unproved; " << subcells << " proof sub-cells"
      << (r.handover.empty() ? "; hand-over proved" : "; hand-over NOT proved: " + r.handover) << "\n";
  if (replanned)
    out << "  re-planning: paper V_g*/V_e " << r.paper_speed_ratio << " -> proved "
        << (r.cells.empty() ? r.speed_ratio : r.partition_speed_ratio) << ", guards " << r.paper_guards_total << " -> "
        << (r.cells.empty() ? r.guards_total : r.partition_guards_total) << " (the partition, before merging)\n";
  if (failed)
    out << "  warning: " << failed << " piece(s) failed verification; their speed does not keep the intruder in "
        << "sight (exit 2)\n";
  if (unproved)
    out << "  warning: " << unproved << " piece(s) could not be proved; see their sampled check (exit 2)\n";
}

/// The static cover: what it is, its lower bound, and which plan was delivered.
void print_cover(const Report& r, std::ostream& out) {
  if (r.static_cover && r.static_cover->verdict == cover::CoverVerdict::kProved) {
    const cover::StaticCover& c = *r.static_cover;
    const int g = static_cast<int>(c.guards.size());
    out << "  static cover: " << g << " static guards that share what they see (the art gallery problem), "
        << (r.cover_check.empty() ? "proved" : "NOT proved: " + r.cover_check) << " by " << c.pieces.size()
        << " convex pieces";
    if (c.mobile_cells.empty() && c.patrols.empty())
      out << "; lower bound " << c.lower_bound() << " (gap " << g - c.lower_bound() << ")\n";
    else
      out << " with " << (c.mobile_cells.empty() ? "" : std::to_string(c.mobile_cells.size()) + " mobile cells")
          << (c.mobile_cells.empty() || c.patrols.empty() ? "" : " and ")
          << (c.patrols.empty() ? "" : std::to_string(c.patrols.size()) + " patrols")
          << "; an all-static plan needs at least " << c.lower_bound() << "\n";
  }
  if (r.cover_delivered && std::string(r.plan_kind()) == "mixed") {
    out << "  delivered: a mixed plan (" << r.guards_total << " guards: " << r.static_cover->guards.size()
        << " static that share what they see";
    if (!r.cover_mobile_cells.empty()) out << ", " << r.cover_mobile_cells.size() << " mobile holding proved cells";
    if (r.cover_patrols() > 0) out << ", " << r.cover_patrols() << " patrolling segments at the intruder's speed";
    out << ", V_g*/V_e " << Up{r.speed_ratio} << "; the cell plan needs " << r.cell_guards_total << " at "
        << Up{r.cell_speed_ratio} << ")\n";
  }
  else if (r.cover_delivered)
    out << "  delivered: the static cover (" << r.guards_total << " static guards; the cell plan needs "
        << r.cell_guards_total << " at V_g*/V_e " << Up{r.cell_speed_ratio} << ")\n";
  else if (r.static_cover || !r.cover_note.empty())
    out << "  delivered: the cell plan (" << r.cell_guards_total << " guards)"
        << (r.cover_note.empty() ? "" : "; " + r.cover_note) << "\n";
}

/// One line per piece that is not trivially verified (mobile, split or re-planned), then the verdict.
/// "n = 72" or, with holes, "n = 100 in 11 rings (10 holes)".
std::string size_text(const Report& r) {
  if (!r.cut) return "n = " + std::to_string(r.polygon.size());
  return "n = " + std::to_string(r.cut->input_vertices()) + " in " + std::to_string(r.holes + 1) + " rings (" +
         std::to_string(r.holes) + (r.holes == 1 ? " hole" : " holes") + ")";
}

void print_verification(const Report& r, std::ostream& out) {
  out << "guardspeed verify: " << r.path << " (" << size_text(r) << ", " << r.plans.size() << " pieces)\n";
  out << "  piece  edges  plan      status     sub-cells  lipschitz  bound      paper V/Ve  V/Ve       guards\n";
  char line[256];
  for (std::size_t k = 0; k < r.plans.size(); ++k) {
    const PieceVerification& v = r.verification[k];
    if (r.plans[k].plan == PlanKind::kStatic && v.status == VerifyStatus::kProved) continue;
    std::snprintf(line, sizeof line, "  %5zu  %5zu  %-8s  %-9s  %9d  %9.6f  %9.6f  %10.6f  %9.6f  %d -> %d\n", k,
                  r.partition.pieces[k].vertices.size(), plan_kind_name(r.plans[k].plan).c_str(),
                  verify_status_name(v.status).c_str(), v.check.subcells, v.check.lipschitz_ratio, v.check.bound,
                  v.paper_speed_ratio, piece_speed_ratio(r.mobile[k]), v.paper_guards, guard_count(r.plans[k]));
    out << line;
    const bool replanned = !v.replan.empty();
    if (replanned || v.status != VerifyStatus::kProved) {
      const CellCheck& c = replanned ? v.paper_check : v.check;
      const std::string what = c.reason == "jump"  ? " is where the map jumps; the guard would be at ("
                               : c.reason == "speed" ? " is where the map is faster than the claim; the guard at ("
                                                     : " is hidden from the guard at (";
      if (c.counterexample)
        out << "         counterexample (" << c.reason << "): intruder at (" << c.counterexample->x.get_d() << ", "
            << c.counterexample->y.get_d() << ")" << what << c.counterexample_guard->x.get_d() << ", "
            << c.counterexample_guard->y.get_d() << ")" << (replanned ? "; re-planned: " + v.replan : std::string())
            << "\n";
      else if (!c.reason.empty())
        out << "         not proved (" << c.reason << ")" << (replanned ? "; re-planned: " + v.replan : std::string())
            << (c.sampled ? "; sampled check: " + std::to_string(c.violations) + " violations in " +
                                std::to_string(c.samples) + " samples"
                          : std::string())
            << "\n";
    }
  }
  out << "  all static pieces not listed are proved (kernel test)\n";
  print_verdict_line(r, out);
}

/// A file of many plans: one row each, then the total.
void print_plans_summary(const std::vector<Report>& reports, const std::string& json_path, std::ostream& out) {
  const Report& first = reports.front();
  out << "guardspeed solve: " << first.path << " (" << format_name(first.format) << ", " << reports.size() << " plans"
      << (first.crs.empty() ? "" : ", " + first.crs) << (first.units.empty() ? "" : ", units " + first.units) << ")\n";
  std::vector<std::string> notes;
  for (const Report& r : reports)
    for (const std::string& note : r.polygon.notes)
      if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
  for (const std::string& note : notes) out << "  note: " << note << "\n";
  std::size_t width = 4;
  for (const Report& r : reports) width = std::max(width, std::min<std::size_t>(r.plan_name.size(), 24));
  char line[256];
  std::snprintf(line, sizeof line, "  %-*s  %8s  %6s  %6s  %6s  %9s  %s\n", static_cast<int>(width), "plan", "vertices",
                "guards", "static", "mobile", "V_g*/V_e", "verdict");
  out << line;
  const nlohmann::ordered_json total = plans_total(reports);
  long long vertices = 0;
  for (const Report& r : reports) {
    const int mobile = mobile_guards(r);
    vertices += r.input_vertices;
    std::snprintf(line, sizeof line, "  %-*s  %8d  %6d  %6d  %6d  %9s  %s\n", static_cast<int>(width),
                  r.plan_name.substr(0, 24).c_str(), r.input_vertices, r.guards_total, r.guards_total - mobile, mobile,
                  fixed_up(r.speed_ratio).c_str(),
                  r.proved() ? "proved" : "NOT PROVED");
    out << line;
  }
  std::snprintf(line, sizeof line, "  %-*s  %8lld  %6d  %6d  %6d  %9s  %d of %zu proved\n", static_cast<int>(width), "total",
                vertices, total["guards_total"].get<int>(), total["static_guards"].get<int>(),
                total["mobile_guards"].get<int>(), fixed_up(total["speed_ratio"].get<double>()).c_str(),
                total["proved"].get<int>(), reports.size());
  out << line;
  if (!json_path.empty() && json_path != "-") out << "  json: " << json_path << "\n";
}

void print_summary(const Report& r, const std::string& json_path, const std::string& svg_path, const std::string& html_path,
                   std::ostream& out) {
  int counts[3] = {0, 0, 0}, mobile_guards = 0, leftover = 0;
  for (std::size_t k = 0; k < r.plans.size(); ++k) {
    ++counts[static_cast<int>(r.plans[k].plan)];
    leftover += r.partition.pieces[k].leftover;
  }
  for (const GuardCell& g : guard_cells(r)) mobile_guards += g.kind == GuardKind::kMobile;
  out << "guardspeed solve: " << r.path << " (" << format_name(r.format) << ", " << size_text(r) << ")\n";
  for (const std::string& note : r.polygon.notes) out << "  note: " << note << "\n";
  out << "  guards: " << r.guards_total << "   (";
  if (r.cover_delivered)
    out << (std::string(r.plan_kind()) == "mixed" ? "a mixed plan; " : "the static cover; ");
  else if (!r.cells.empty())
    out << r.cells.size() << " cells merged " << merge_method_name(r.merge) << " from " << r.plans.size()
        << " pieces, which need " << r.partition_guards_total << "; ";
  if (r.cut)
    out << "floor((n+2h)/3) = " << r.holes_cut_bound << ", floor((n+h)/3) = " << r.holes_static_bound;
  else
    out << "floor(n/3) = " << r.chvatal_bound;
  if (r.rule == PartitionRule::kOrthogonal)
    out << ", floor(n/4) = " << r.orthogonal_bound << "; " << r.quadrilaterals.size() << " convex quadrilaterals";
  out << ")\n";
  if (!r.rule_trials.empty()) {
    out << "  partition rule: " << partition_rule_name(r.rule) << ", the best of";
    for (std::size_t i = 0; i < r.rule_trials.size(); ++i) {
      const RuleTrial& t = r.rule_trials[i];
      out << (i ? "; " : " ") << partition_rule_name(t.rule) << " " << t.guards_total << " guards at "
          << t.speed_ratio << (t.proved ? "" : " (not proved)");
    }
    out << "\n";
  }
  if (r.cut)
    out << "  holes: " << r.holes << " cut open; " << std::count(r.loop_pieces.begin(), r.loop_pieces.end(), 1)
        << " pieces on loops round them (static guards; " << r.loop_static_pieces << " of them were mobile; "
        << (r.cut->choice == HoleCuts::kShortest ? "shortest" : "longest") << " cuts), "
        << r.wrap_splits << " piece(s) split again as they went round a hole\n";
  if (!r.cut && r.rule != PartitionRule::kOrthogonal && orthogonal_rule_applies(r.polygon.vertices))
    out << "  (an orthogonal polygon: --partition-rule orthogonal plans groups of convex quadrilaterals, against "
           "floor(n/4) = "
        << r.polygon.size() / 4 << ")\n";
  if (r.cover_delivered && std::string(r.plan_kind()) == "mixed") {
    out << "  guard speed: V_g* = " << Up{mul_up(r.speed_ratio, r.evader_speed)} << (r.units.empty() ? "" : " " + r.units + "/s")
        << "  (V_g*/V_e = " << Up{r.speed_ratio}
        << ", " << r.cover_mobile_cells.size() + r.cover_patrols() << " mobile guard(s), the rest static)\n";
  } else if (mobile_guards == 0 || r.cover_delivered) {
    out << "  guard speed: 0 (every guard is static)\n";
  } else {
    out << "  guard speed: V_g* = " << Up{mul_up(r.speed_ratio, r.evader_speed)} << (r.units.empty() ? "" : " " + r.units + "/s")
        << "  (V_g*/V_e = " << Up{r.speed_ratio}
        << ", " << mobile_guards << " mobile guard(s), solver " << solvers::solver_name(r.solver) << ")\n";
    double fixed = 0;
    bool any_joint = false;
    for (const auto& ms : r.mobile)
      for (const MobilePlan& m : ms)
        if (m.joint) {
          any_joint = true;
          fixed = std::max(fixed, m.joint->fixed_ratio);
        }
    if (any_joint)
      out << "  joint program: V_g*/V_e " << Up{fixed} << " with the fixed roadmap -> " << Up{r.speed_ratio}
          << " with hubs and spoke ends moved\n";
    int unsolved = 0;
    for (const auto& ms : r.mobile)
      for (const MobilePlan& m : ms) unsolved += m.speed.status != solvers::SolveStatus::kOptimal;
    if (unsolved)
      out << "  warning: the solver did not reach a verified optimum on " << unsolved
          << " piece(s); see solver_status in the JSON report\n";
  }
  out << "  pieces: " << r.plans.size() << "   static " << counts[0] << ", mobile " << counts[1]
      << ", split " << counts[2] << (leftover ? ", one leftover" : "") << "\n";
  print_verdict_line(r, out);
  print_cover(r, out);
  if (!json_path.empty() && json_path != "-") out << "  json: " << json_path << "\n";
  if (!svg_path.empty() && svg_path != "-") out << "  svg:  " << svg_path << "\n";
  if (!html_path.empty() && html_path != "-") out << "  html: " << html_path << "\n";
}

}  // namespace

/// The options every subcommand shares (the plan it works on).
struct PlanArgs {
  std::string file, format, rule = "hybrid", solver = "closed-form", roadmap = "exact";
  double evader_speed = 1.0, ompl_budget = 0.1;
  long long ompl_iterations = 0;
  unsigned seed = 1;
  bool joint = false, no_verify = false, no_replan = false, progress = false, no_merge = false;
  int verify_samples = 2000, merge_group = 6, merge_mobile_group = 3, merge_max_reflex = 5, threads = 0;
  std::string merge = "optimal", max_speed_ratio, hole_cuts = "best", plan = "auto", units, crs;
  std::string layer, feature, name_field, where;
  int cover_max_vertices = 5000;
  bool no_patrols = false;
  double time_limit = 0;
  int max_coordinate_bits = kDefaultMaxCoordinateBits;

  void add_to(CLI::App* cmd, bool verify_optional) {
    cmd->add_option("FILE", file,
                    "Floor plan: .pol (AGPLIB), .poly (CGAL), .wkt, .geojson/.json, .csv, .graphml[.xz]; through "
                    "GDAL .gpkg, .shp, .fgb, .kml, .gml, .dxf. A file of many plans (a layer, a FeatureCollection, a "
                    "MULTIPOLYGON): solve plans each, the other commands one (--feature)")
        ->required();
    cmd->add_option("--layer", layer,
                    "The layer to read: of a GeoPackage or other GIS source of many layers; of a DXF drawing, the "
                    "layer whose closed outlines are the walls (default: every layer)");
    cmd->add_option("--feature", feature,
                    "Plan only the plan of this name in a file of many (a feature's id, or its --name-field value; "
                    "NAME picks the parts NAME.1, NAME.2, ... of a multi-part feature)");
    cmd->add_option("--name-field", name_field,
                    "The property (field) whose value names each plan of a file of many (default: the feature id)");
    cmd->add_option("--where", where,
                    "Only the features of a GIS source that match this OGR SQL filter, e.g. \"storey = 2\" "
                    "(through GDAL; --format gdal reads a GeoJSON so)");
    cmd->add_option("--evader-speed", evader_speed, "Intruder's top speed V_e (> 0, default 1)");
    cmd->add_option("--format", format, "Input format, overriding the extension: pol, poly, wkt, "
                                        "geojson, csv, graphml");
    cmd->add_option("--partition-rule", rule,
                    "Diagonal rule: hybrid (default, linear), fewest-arcs (O'Rourke, quadratic), "
                    "leaf-rooted (can reach floor(n/3); for study), orthogonal (orthogonal polygons "
                    "only, without holes, at most 5000 vertices: groups of convex quadrilaterals, against floor(n/4)), best (every rule that "
                    "applies, each merged: the fewest guards, then the lowest speed)");
    cmd->add_option("--solver", solver,
                    "Speed program solver: closed-form (default, exact optimum), ipopt, nlopt-slsqp, "
                    "nlopt-cobyla, nlopt-ccsaq, nlopt-auglag");
    cmd->add_option("--roadmap", roadmap,
                    "Roadmap builder: exact (default: geodesic legs), or an OMPL planner for comparison: "
                    "prmstar, lazyprmstar, rrtstar, informedrrtstar, bitstar, fmtstar");
    cmd->add_option("--ompl-budget", ompl_budget, "Planning time per leg for OMPL builders, seconds (default 0.1)");
    cmd->add_option("--ompl-iterations", ompl_iterations,
                    "Stop each OMPL leg after N planner iterations instead of the time budget, so that runs "
                    "repeat exactly for a seed (not for prmstar)");
    cmd->add_option("--seed", seed, "Random seed for OMPL builders and simulated intruders (default 1)");
    cmd->add_flag("--joint", joint,
                  "Also solve the joint program: hub and spoke ends move inside their regions (Ipopt, "
                  "cross-checked with NLopt; verified exactly, never worse than the fixed roadmap)");
    if (verify_optional)
      cmd->add_flag("--no-verify", no_verify, "Skip verifying the strategy (the paper's V_g*, unchecked)");
    cmd->add_flag("--no-replan", no_replan,
                  "Report pieces that fail verification as failed instead of re-planning them");
    cmd->add_option("--verify-samples", verify_samples,
                    "Grid points per mobile piece for the sampled check, which runs where the proof gives up "
                    "(default 2000; boundary, reflex-vertex and shadow-ray samples come on top)");
    cmd->add_flag("--no-merge", no_merge, "Deliver the paper's partition: one cell per piece (same as --merge none)");
    cmd->add_option("--merge", merge,
                    "How pieces merge into guard cells: optimal (default: fewest guards, a tree dynamic program), "
                    "greedy, exhaustive (small plans only), none");
    cmd->add_option("--merge-group", merge_group, "Pieces per cell the optimal merge considers (1-12, default 6)");
    cmd->add_option("--merge-mobile-group", merge_mobile_group,
                    "Largest union (in pieces) the merge tries with one mobile guard (0-12, default 3; 0: static "
                    "merging only)");
    cmd->add_option("--merge-max-reflex", merge_max_reflex,
                    "Most reflex vertices a union tried with one mobile guard may have (1-16, default 5; a union of k pieces at most k + 2 as well)");
    cmd->add_option("--max-speed-ratio", max_speed_ratio,
                    "Cap on any guard's proved V_g*/V_e (default: the partition's own system ratio); pieces "
                    "above it get static guards");
    cmd->add_option("--threads", threads,
                    "Worker threads for verification and merging (default 0: one per core, at most 8; the "
                    "results do not depend on it)");
    cmd->add_option("--units", units,
                    "The plan's length unit, for scale bars and the report: m, cm, mm, km, ft, in (a label: no "
                    "number is converted; default unstated)");
    cmd->add_option("--crs", crs,
                    "The plan's coordinate reference system, EPSG:<code> (e.g. EPSG:25832), written into the GeoJSON "
                    "(so GIS tools do not take the plan for degrees) and the report; a label, nothing is reprojected");
    cmd->add_option("--hole-cuts", hole_cuts,
                    "Which diagonals cut holes open: best (default: plan both and keep the fewer guards), "
                    "shortest, longest");
    cmd->add_option("--plan", plan,
                    "Which plan: cells (each guard owns cells of the partition; mobile guards allowed), cover (the "
                    "static cover: the fewest static guards that together see the floor, the art gallery problem), "
                    "fewest (both; the one with fewer guards), auto (default: fewest at --max-speed-ratio 0, "
                    "else cells)");
    cmd->add_option("--cover-max-vertices", cover_max_vertices,
                    "The static cover runs on plans of at most this many vertices, else the cell plan is "
                    "delivered and the report says so (default 5000)");
    cmd->add_flag("--no-patrols", no_patrols,
                  "Mixed plans (--plan fewest) without patrols, guards that follow the intruder's projection on a "
                  "segment at its speed; only static guards and mobile cells");
    cmd->add_option("--time-limit", time_limit,
                    "Stop after this many seconds (default 0: no limit): nothing is written, exit 4, and one line "
                    "names the stage reached");
    cmd->add_option("--max-coordinate-bits", max_coordinate_bits,
                    "Most bits in an exact coordinate's numerator or denominator (default 2048; 64 to 1048576): exact "
                    "arithmetic costs grow with them");
    cmd->add_flag("--progress", progress, "Report each stage on stderr (automatic for n >= 20000)");
  }

  SolveOptions options() const {
    SolveOptions o;
    o.evader_speed = evader_speed;
    if (rule == "best")
      o.best_rule = true;
    else
      o.rule = parse_partition_rule(rule);
    o.solver = solvers::parse_solver_name(solver);
    // Checked whatever the roadmap builder: a bad value is a bad option even where it is unused.
    if (!(ompl_budget > 0) || ompl_budget > 3600) throw Error("--ompl-budget must be in (0, 3600] seconds");
    if (ompl_iterations < 0 || ompl_iterations > 100000000)
      throw Error("--ompl-iterations must be between 0 (use the time budget) and 100000000");
    if (roadmap != "exact") {
      o.ompl = roadmap::OmplOptions{roadmap::parse_ompl_planner(roadmap), ompl_budget, seed};
      o.ompl->iterations = static_cast<unsigned>(ompl_iterations);
      roadmap::check_ompl_options(*o.ompl);  // before any planning
    }
    if (!format.empty()) o.format = parse_format_name(format);
    if (verify_samples < 16 || verify_samples > 10000000)
      throw Error("--verify-samples must be between 16 and 10000000");
    if (progress) o.progress_min_vertices = 0;
    o.joint = joint;
    o.verify = !no_verify;
    o.replan = !no_replan;
    o.verify_options.grid_samples = verify_samples;
    o.merge = no_merge || no_verify ? MergeMethod::kNone : parse_merge_method(merge);
    o.merge_group = merge_group;
    o.merge_mobile = merge_mobile_group > 1;
    o.merge_mobile_group = merge_mobile_group;
    o.merge_max_reflex = merge_max_reflex;
    o.threads = threads;
    if (hole_cuts == "shortest") o.hole_cuts = HoleCuts::kShortest;
    else if (hole_cuts == "longest") o.hole_cuts = HoleCuts::kLongest;
    else if (hole_cuts != "best") throw Error("unknown --hole-cuts '" + hole_cuts + "' (best, shortest, longest)");
    if (!max_speed_ratio.empty()) {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(max_speed_ratio, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != max_speed_ratio.size() || !std::isfinite(v))
        throw Error("--max-speed-ratio must be a number from 0 to 1e12");
      o.max_speed_ratio = v;
    }
    o.plan = parse_plan_choice(plan);
    o.units = units;
    o.crs = crs;
    o.input = {layer, feature, name_field, where};
    o.cover_max_vertices = cover_max_vertices;
    if (no_patrols) o.cover.patrol_passes = 0;
    o.max_coordinate_bits = max_coordinate_bits;
    if (!(time_limit >= 0) || time_limit > 1e9)
      throw Error("--time-limit must be a number of seconds from 0 (no limit) to 1e9");
    check_options(o);
    return o;
  }
};

struct SimulateArgs {
  std::string model = "random-walk", path_file, animation, json, html;
  double speed_factor = 1.0, step_length = 0;
  int steps = 2000, start_piece = -1;
  bool sweep = false;

  void add_to(CLI::App* cmd) {
    cmd->add_option("--intruder", model, "Intruder model: random-walk (default), shadow-seeker, wall-hugger, path");
    cmd->add_option("--path", path_file, "Path file for --intruder path: one 'x y' per line");
    cmd->add_option("--speed-factor", speed_factor, "Guards move at most this fraction of their V_g* (default 1)");
    cmd->add_option("--steps", steps, "Time steps (default 2000)");
    cmd->add_option("--step-length", step_length,
                    "Intruder's move per step (default: 1/1000 of the bounding box diagonal)");
    cmd->add_option("--start-piece", start_piece, "Start the intruder in this piece (default: chosen by --seed)")
        ->check(CLI::Range(0, 100000000));
    cmd->add_option("--animation", animation, "Write an animated SVG of the run here");
    cmd->add_option("--json", json, "Write the run (or the sweep) as JSON here ('-' for stdout)");
    cmd->add_option("--html", html,
                    "Write the interactive viewer with the run played back here (a self-contained page; not with "
                    "--sweep; '-' for stdout)");
    cmd->add_flag("--sweep", sweep,
                  "For each piece with a mobile guard, lower the speed factor from 1 in steps of 0.05 and "
                  "report where tracking first breaks (intruder started in that piece)");
  }
};

/// The first guard cell of piece k.
int first_cell_of(const PolygonStrategy& s, int piece) {
  for (int i = 0; i < s.size(); ++i)
    if (s.cell(i).cell().piece == piece) return i;
  for (int i = 0; i < s.size(); ++i) {  // a piece merged into a larger cell
    const std::vector<int>& in = s.cell(i).cell().pieces;
    if (std::find(in.begin(), in.end(), piece) != in.end()) return i;
  }
  throw Error("--start-piece " + std::to_string(piece) + " is not a piece of this plan");
}

int run_simulate(const Report& report, const PlanArgs& plan, const SimulateArgs& args, std::ostream& out) {
  const PolygonStrategy strategy = report_strategy(report);
  // The strategy lives in the stages' frame (input coordinates times 2^k): lengths and speeds go
  // in scaled, positions come out unscaled; times and speed ratios do not change.
  const int k = report.frame_exponent;
  const auto unscaled = [k](const PointD& p) { return PointD{std::ldexp(p.x, -k), std::ldexp(p.y, -k)}; };
  const double evader_speed = std::ldexp(report.evader_speed, k);
  SimulationOptions o;
  o.model = parse_intruder_model(args.model);
  o.speed_factor = args.speed_factor;
  o.steps = args.steps;
  o.step_length = std::ldexp(args.step_length, k);
  o.seed = plan.seed;
  if (!(args.step_length >= 0) || !std::isfinite(args.step_length)) throw Error("--step-length must be >= 0");
  if (o.model == IntruderModel::kPath) {
    if (args.path_file.empty()) throw Error("--intruder path needs --path FILE");
    o.path = read_path_file(args.path_file);
    for (PointD& p : o.path) p = {std::ldexp(p.x, k), std::ldexp(p.y, k)};
  }
  if (args.start_piece >= 0) o.start_cell = first_cell_of(strategy, args.start_piece);
  out << "guardspeed simulate: " << report.path << " (" << size_text(report) << ", " << report.guards_total
      << " guards" << (strategy.has_cover() ? std::string(report.plan_kind()) == "mixed" ? ", a mixed plan" : ", the static cover" : "")
      << ", system V_g*/V_e = " << Up{report.speed_ratio} << ")\n";
  if (args.sweep) {
    out << "  sweep, intruder " << args.model << ", " << o.steps << " steps per run\n";
    out << "  (tracking breaks when the guard of the intruder's piece loses sight of it)\n";
    out << "  piece  V_g*/V_e    tracked at 1   tracking first breaks at factor\n";
    bool lost_at_one = false;
    std::vector<int> swept;
    for (int i = 0; i < strategy.size(); ++i) {
      const GuardCell& c = strategy.cell(i).cell();
      if (c.kind == GuardKind::kMobile &&
          (args.start_piece < 0 || c.piece == args.start_piece ||
           std::find(c.pieces.begin(), c.pieces.end(), args.start_piece) != c.pieces.end()))
        swept.push_back(i);
    }
    if (swept.empty()) out << "  no piece has a mobile guard: every guard is static, nothing to sweep\n";
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (std::size_t n = 0; n < swept.size(); ++n) {
      const int i = swept[n];
      const GuardCell& c = strategy.cell(i).cell();
      if (swept.size() > 3 || plan.progress)
        std::cerr << "guardspeed: sweeping piece " << c.piece << " (" << n + 1 << " of " << swept.size() << ")\n";
      SimulationOptions run = o;
      const SweepResult sw = sweep_cell(strategy, evader_speed, i, run);
      std::string breaks = "none down to 0.05";
      if (sw.breaks_at > 0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2f (first loss at t = %.4g)", sw.breaks_at, sw.first_loss_time);
        breaks = buf;
      }
      lost_at_one |= sw.breaks_at >= 1;
      rows.push_back({{"piece", c.piece}, {"speed_ratio", c.speed_ratio}, {"tracked_at_one", sw.tracked_at_one},
                      {"breaks_at", sw.breaks_at > 0 ? nlohmann::ordered_json(sw.breaks_at) : nlohmann::ordered_json(nullptr)},
                      {"first_loss_time", sw.first_loss_time}});
      const double at_one = sw.tracked_at_one;
      char line[200];
      std::snprintf(line, sizeof line, "  %5d  %9s  %12.1f%%   %s\n", c.piece, fixed_up(c.speed_ratio).c_str(), 100 * at_one,
                    breaks.c_str());
      out << line;
    }
    if (!args.json.empty())
      write_output(args.json, [&](std::ostream& s) {
        s << nlohmann::ordered_json{{"schema", "guardspeed-simulation/1"}, {"input", report.path},
                                    {"intruder", args.model}, {"steps", o.steps}, {"sweep", rows}}
                 .dump(1)
          << "\n";
      });
    return lost_at_one ? kExitUnverified : 0;  // the strategy's promise broken at V_g*
  }
  SimulationResult r;
  try {
    r = simulate(strategy, evader_speed, o);
    for (auto* loss : {&r.first_loss, &r.first_own_loss})
      if (*loss) (*loss)->where = unscaled((*loss)->where), (*loss)->guard = unscaled((*loss)->guard);
  } catch (const Error& e) {
    if (o.model == IntruderModel::kPath) throw Error(args.path_file + ": " + e.what());
    throw;
  }
  out << "  intruder " << intruder_model_name(o.model) << ", guards at " << o.speed_factor << " x V_g*, " << r.steps
      << " steps, time " << r.duration << "\n";
  char share[128];
  std::snprintf(share, sizeof share, "%.2f%% of steps (by its own piece's guard: %.2f%%)", 100 * r.share_in_sight(),
                r.steps ? 100.0 * r.steps_own_guard / r.steps : 100.0);
  out << "  in sight: " << share << "\n";
  if (r.first_loss) {
    const SightLoss& l = *r.first_loss;
    out << "  first loss of sight: step " << l.step << ", t = " << l.time << ", intruder at (" << l.where.x << ", "
        << l.where.y << ") in piece " << l.piece << ", its guard at (" << l.guard.x << ", " << l.guard.y << ")\n";
  } else {
    out << "  never lost sight\n";
  }
  if (r.first_own_loss && !(r.first_loss && r.first_loss->step == r.first_own_loss->step)) {
    const SightLoss& l = *r.first_own_loss;
    out << "  first loss by its own piece's guard: step " << l.step << ", t = " << l.time << ", intruder at ("
        << l.where.x << ", " << l.where.y << ") in piece " << l.piece << ", its guard at (" << l.guard.x << ", "
        << l.guard.y << ")\n";
  }
  if (!args.json.empty()) {
    const auto loss = [](const std::optional<SightLoss>& l) {
      if (!l) return nlohmann::ordered_json(nullptr);
      return nlohmann::ordered_json{{"step", l->step},   {"time", l->time},
                                    {"where", {l->where.x, l->where.y}}, {"piece", l->piece},
                                    {"guard", {l->guard.x, l->guard.y}}};
    };
    write_output(args.json, [&](std::ostream& s) {
      s << nlohmann::ordered_json{{"schema", "guardspeed-simulation/1"},
                                  {"input", report.path},
                                  {"intruder", intruder_model_name(o.model)},
                                  {"speed_factor", o.speed_factor},
                                  {"seed", o.seed},
                                  {"steps", r.steps},
                                  {"duration", r.duration},
                                  {"in_sight_share", r.share_in_sight()},
                                  {"own_guard_share", r.steps ? static_cast<double>(r.steps_own_guard) / r.steps : 1.0},
                                  {"first_loss", loss(r.first_loss)},
                                  {"first_own_loss", loss(r.first_own_loss)}}
               .dump(1)
        << "\n";
    });
  }
  if (!args.animation.empty()) {
    write_output(args.animation, [&](std::ostream& s) { write_animation(strategy, r, s); });
    if (args.animation != "-") out << "  animation: " << args.animation << "\n";
  }
  if (!args.html.empty()) {
    write_output(args.html, [&](std::ostream& s) { write_html(report, &r, s); });
    if (args.html != "-") out << "  viewer: " << args.html << "\n";
  }
  return (r.first_loss || r.first_own_loss) && o.speed_factor >= 1 ? kExitUnverified : 0;
}

/// Exit status of a run: 2 when any plan in the final report is not proved (failed, unproved,
/// or not checked because of --no-verify), or the hand-over premises fail.
int verdict_exit(const Report& r) { return r.proved() ? 0 : kExitUnverified; }

int main(int argc, char** argv) {
  CLI::App app{"guardspeed: how fast must guards move to keep an intruder in sight in a floor plan"};
  app.footer(
      "Input limits (each refused with one line and exit 1): files and standard input up to 512 MiB, .xz\n"
      "expanding to at most 200 times its size (and 512 MiB), at most 1,000,000 vertices, numbers of at most\n"
      "4096 characters and exponents within +-400, JSON nested at most 64 deep, coordinates up to 1e300, a\n"
      "span of at least 1e-300, at most 1e15 spans from the origin, at most 2048 bits in an exact coordinate's\n"
      "numerator and denominator (--max-coordinate-bits), no two vertices equal as doubles, no JSON member twice;\n"
      "only regular files (pipe others to -). The orthogonal rule: at most 5000 vertices, no holes; the static\n"
      "cover: at most --cover-max-vertices (5000). Evader speeds from 1e-250 to 1e250.\n"
      "Holes: rings must not cross or touch, holes lie inside the outer ring and not inside each other.\n"
      "Outputs: checked before any work (the folder exists and can be written; not a folder, FIFO or device; not\n"
      "an input), written to a temporary file and renamed into place when all are written; a failed or stopped\n"
      "run leaves the old files as they were.\n"
      "Exit codes: 0 proved, 1 bad input or options, 2 not proved, 3 internal error, 4 time limit (--time-limit).");
  app.require_subcommand(1);
  app.set_version_flag("--version", "guardspeed " GUARDSPEED_VERSION);

  PlanArgs plan_args;
  std::string json_path, svg_path, geojson_path, gpkg_path, html_path, report_detail = "full";
  bool quiet = false;
  CLI::App* solve = app.add_subcommand(
      "solve", "Partition a floor plan into pieces, plan a guard for each, verify, report JSON/SVG");
  plan_args.add_to(solve, true);
  // --json and --svg, for solve ("Write") and verify ("Also write").
  auto add_outputs = [&json_path, &svg_path, &geojson_path, &gpkg_path, &html_path, &report_detail](CLI::App* cmd,
                                                                                       const std::string& verb) {
    cmd->add_option("--json", json_path, verb + " the JSON report here ('-' for stdout)");
    cmd->add_option("--report", report_detail,
                    "How much --json holds: full (default), cells (no pieces), summary (counts, guards, speeds and "
                    "verdicts; no per-piece or per-cell list: small for any plan)");
    cmd->add_option("--svg", svg_path, verb + " the SVG picture here ('-' for stdout)");
    cmd->add_option("--html", html_path,
                    verb + " the interactive viewer here: one self-contained page (pan, zoom, a cell's guard, speed "
                           "and proof on click; no network) ('-' for stdout)");
    cmd->add_option("--geojson", geojson_path,
                    verb + " the plan as GeoJSON here: pieces, cells, guards, hubs, spokes, pockets, zones "
                           "('-' for stdout)");
    cmd->add_option("--gpkg", gpkg_path,
                    verb + " the plan as a GeoPackage here (GDAL): one layer per kind (floor_plan, pieces, cells, "
                           "static_guards, hubs, spokes, pockets, zones), in the plan's CRS");
  };
  add_outputs(solve, "Write");
  solve->add_flag("--quiet,-q", quiet, "Do not print the summary");

  CLI::App* verify = app.add_subcommand(
      "verify", "Plan as solve does, then print the verification of every piece's strategy (exit 2 if any "
                "plan is unverified)");
  plan_args.add_to(verify, false);
  add_outputs(verify, "Also write");
  std::string certificate_path;
  verify->add_option("--certificate", certificate_path,
                     "Write every guard cell's proof here (JSON: each sub-cell, its guard set, the test it passed; "
                     "'-' for stdout)");

  CLI::App* front_cmd = app.add_subcommand(
      "front", "The trade-off between guards and speed: the Pareto front of (guards, proved V_g*/V_e), each point "
               "a plan that solve --max-speed-ratio R reproduces");
  plan_args.add_to(front_cmd, false);
  std::string front_csv, front_json, front_svg;
  front_cmd->add_option("--csv", front_csv, "Write the front as CSV here ('-' for stdout)");
  front_cmd->add_option("--json", front_json, "Write the front as JSON here ('-' for stdout)");
  front_cmd->add_option("--svg", front_svg, "Write a plot of the front here ('-' for stdout)");

  for (CLI::App* cmd : {verify, front_cmd})
    cmd->add_flag("--quiet,-q", quiet, "Print nothing on stdout (the exit code and the written files say it all)");

  CLI::App* batch_cmd = app.add_subcommand(
      "batch", "Plan many floor plans, a solve process each, N at a time: a JSON report each in --out DIR and "
               "DIR/summary.csv (one row per plan; a plan that fails is a row, not a stop)");
  cli::BatchOptions batch;
  PlanArgs batch_plan;
  batch_cmd->add_option("FILES", batch.files, "Floor plans");
  std::string files_from;
  batch_cmd->add_option("--files-from", files_from,
                        "Also solve the plans listed in this file, one path per line ('#' comments; '-' for stdin)");
  batch_cmd->add_flag("--resume", batch.resume,
                      "Skip plans whose report is already in --out (written whole: a killed run leaves none half "
                      "done) and keep their rows");
  batch_cmd->add_flag("--svg", batch.svg, "Also write DIR/<name>.svg per plan");
  batch_cmd->add_flag("--geojson", batch.geojson, "Also write DIR/<name>.geojson per plan");
  batch_cmd->add_flag("--html", batch.html, "Also write DIR/<name>.html (the interactive viewer) per plan");
  batch_cmd->add_option("--out", batch.out_dir, "Folder for the reports and summary.csv")->required();
  batch_cmd->add_option("-j,--jobs", batch.jobs, "Plans solved at once (default: the CPUs this process may use)");
  batch_cmd->add_option("--evader-speed", batch_plan.evader_speed, "Intruder's top speed V_e (> 0, default 1)");
  batch_cmd->add_option("--format", batch_plan.format, "Input format for every plan, overriding extensions");
  batch_cmd->add_option("--units", batch_plan.units, "Every plan's length unit (as for solve)");
  batch_cmd->add_option("--crs", batch_plan.crs, "Every plan's coordinate reference system (as for solve)");
  batch_cmd->add_option("--layer", batch_plan.layer, "The layer of every GIS file (as for solve)");
  batch_cmd->add_option("--where", batch_plan.where, "The features of every GIS file to plan (as for solve)");
  batch_cmd->add_option("--name-field", batch_plan.name_field,
                        "The property naming each plan of a file of many (as for solve); each plan is a row "
                        "FILE#NAME in summary.csv");
  batch_cmd->add_option("--partition-rule", batch_plan.rule, "Diagonal rule (as for solve)");
  batch_cmd->add_option("--merge", batch_plan.merge, "How pieces merge into cells (as for solve)");
  batch_cmd->add_option("--max-speed-ratio", batch_plan.max_speed_ratio, "Cap on any guard's proved V_g*/V_e");
  batch_cmd->add_flag("--no-merge", batch_plan.no_merge, "The paper's partition, one cell per piece");
  batch_cmd->add_flag("--no-replan", batch_plan.no_replan, "Do not re-plan pieces that are not proved");
  batch_cmd->add_option("--time-limit", batch_plan.time_limit,
                        "Seconds per plan (default 0: no limit); a plan stopped by it is a row with exit code 4");
  batch_cmd->add_flag("--quiet,-q", quiet, "Print nothing on stdout (the exit code and the written files say it all)");

  CLI::App* simulate_cmd = app.add_subcommand(
      "simulate", "Plan and verify as solve does, then simulate an intruder against the guards (exit 2 if sight "
                  "is lost at speed factor >= 1)");
  plan_args.add_to(simulate_cmd, false);
  SimulateArgs sim_args;
  sim_args.add_to(simulate_cmd);
  simulate_cmd->add_flag("--quiet,-q", quiet, "Print nothing on stdout (the exit code and the written files say it all)");

  CLI::App* generate_cmd = app.add_subcommand(
      "generate", "Write a random floor plan as WKT, simple by construction at any size: star (star-shaped, "
                  "--vertices up to 1000000), comb (orthogonal), pillars and corridor (with holes)");
  std::string gen_kind, gen_out = "-";
  int gen_vertices = 1000, gen_teeth = 10, gen_pillars = 6, gen_alcoves = 4;
  unsigned long long gen_seed = 1;
  double gen_radius = 1e7;
  generate_cmd->add_option("KIND", gen_kind, "star, comb, pillars or corridor")->required();
  generate_cmd->add_option("--vertices", gen_vertices, "star: vertices (3 to 1000000; default 1000)");
  generate_cmd->add_option("--radius", gen_radius, "star: the largest radius (1 to 1e15; default 1e7)");
  generate_cmd->add_option("--teeth", gen_teeth, "comb: teeth (1 to 250000; default 10)");
  generate_cmd->add_option("--pillars", gen_pillars, "pillars, corridor: pillars (holes; default 6)");
  generate_cmd->add_option("--alcoves", gen_alcoves, "pillars, corridor: alcoves off the walls (default 4)");
  generate_cmd->add_option("--seed", gen_seed, "Random seed (default 1); the same seed gives the same plan");
  generate_cmd->add_option("--out,-o", gen_out, "Write the plan here (default '-': stdout)");

  OutputFiles outputs;
  g_outputs = &outputs;
  install_output_signal_handlers();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "guardspeed: error: " << one_line(e.what()) << " (see guardspeed --help)\n";
    return kExitBadInput;
  }

  try {
    // Outputs are checked and opened before any work: at most one on stdout, no two on one file,
    // none on a file being read, each in a folder that exists and can be written.
    {
      std::vector<InputFile> inputs{{"the floor plan", plan_args.file}};
      if (simulate_cmd->parsed()) inputs.push_back({"the --path file", sim_args.path_file});
      const std::vector<std::pair<std::string, std::string>> named{
          {"--json", json_path}, {"--svg", svg_path}, {"--geojson", geojson_path}, {"--gpkg", gpkg_path}, {"--html", html_path},
          {"--html", sim_args.html}, {"--certificate", certificate_path},
          {"--csv", front_csv}, {"--json", front_json}, {"--svg", front_svg}, {"--animation", sim_args.animation},
          {"--json", sim_args.json}};
      for (const auto& [option, path] : named) outputs.add(option, path, inputs);
      if (simulate_cmd->parsed() && sim_args.sweep && !sim_args.html.empty())
        throw Error("--html plays back one run; it does not go with --sweep");
    }
    if (generate_cmd->parsed()) {
      outputs.add("--out", gen_out, {});
      Polygon p;
      if (gen_kind == "star") {
        if (gen_vertices < 3 || gen_vertices > 1000000) throw Error("--vertices must be between 3 and 1000000");
        p = star_polygon(gen_vertices, gen_seed, gen_radius);
      } else if (gen_kind == "comb") {
        if (gen_teeth < 1 || gen_teeth > 250000) throw Error("--teeth must be between 1 and 250000");
        p = random_comb_polygon(gen_teeth, gen_seed);
      } else if (gen_kind == "pillars" || gen_kind == "corridor") {
        if (gen_pillars < 0 || gen_pillars > 10000 || gen_alcoves < 0 || gen_alcoves > 10000)
          throw Error("--pillars and --alcoves must be between 0 and 10000");
        p = gen_kind == "pillars" ? random_pillared_room(gen_pillars, gen_alcoves, gen_seed)
                                  : random_corridor_loop(gen_alcoves, gen_pillars, gen_seed);
      } else {
        throw Error("unknown plan kind '" + gen_kind + "' (star, comb, pillars, corridor)");
      }
      write_output(gen_out, [&](std::ostream& o) { o << polygon_wkt(p); });
      commit_outputs();
      return 0;
    }
    if (batch_cmd->parsed()) {
      (void)batch_plan.options();  // every option checked before any plan is read
      std::ostringstream speed;
      speed.precision(17);
      speed << batch_plan.evader_speed;
      batch.solve_args = {"--evader-speed", speed.str(), "--partition-rule", batch_plan.rule,
                          "--merge", batch_plan.no_merge ? "none" : batch_plan.merge};
      if (!batch_plan.format.empty()) batch.solve_args.insert(batch.solve_args.end(), {"--format", batch_plan.format});
      if (!batch_plan.units.empty()) batch.solve_args.insert(batch.solve_args.end(), {"--units", batch_plan.units});
      if (!batch_plan.crs.empty()) batch.solve_args.insert(batch.solve_args.end(), {"--crs", batch_plan.crs});
      if (!batch_plan.layer.empty()) batch.solve_args.insert(batch.solve_args.end(), {"--layer", batch_plan.layer});
      if (!batch_plan.where.empty()) batch.solve_args.insert(batch.solve_args.end(), {"--where", batch_plan.where});
      if (!batch_plan.name_field.empty())
        batch.solve_args.insert(batch.solve_args.end(), {"--name-field", batch_plan.name_field});
      if (!batch_plan.max_speed_ratio.empty())
        batch.solve_args.insert(batch.solve_args.end(), {"--max-speed-ratio", batch_plan.max_speed_ratio});
      if (batch_plan.no_replan) batch.solve_args.push_back("--no-replan");
      if (batch_plan.time_limit > 0) {
        std::ostringstream limit;
        limit.precision(17);
        limit << batch_plan.time_limit;
        batch.solve_args.insert(batch.solve_args.end(), {"--time-limit", limit.str()});
      }
      for (const std::string& f : batch.files)
        if (f == "-") throw Error("batch reads files; '-' (standard input) is for solve, verify and simulate");
      if (!files_from.empty())
        for (std::string& f : cli::read_file_list(files_from)) batch.files.push_back(std::move(f));
      if (batch.files.empty()) throw Error("batch: no floor plans given (FILES or --files-from)");
      std::error_code ec;
      const std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
      if (ec) throw Error("batch: cannot find its own executable");
      const int failed = cli::run_batch(batch, self);
      if (!quiet)
        std::cout << "guardspeed batch: " << batch.files.size() << " plans, " << failed
                  << " not proved or failed; reports and summary.csv in " << batch.out_dir << "\n";
      return failed ? kExitUnverified : 0;
    }
    const SolveOptions options = plan_args.options();
    const ReportDetail detail = parse_report_detail(report_detail);
    start_time_limit(plan_args.time_limit);
    ProgressFn report_progress = [](const std::string& message) { std::cerr << "guardspeed: " << message << "\n"; };
    if (front_cmd->parsed()) {
      if (options.max_speed_ratio) throw Error("front sweeps --max-speed-ratio itself; drop it");
      if (options.best_rule)
        throw Error("front plans one partition (the best rule may differ from cap to cap); give one --partition-rule");
      const bool dashes = front_csv == "-" || front_json == "-" || front_svg == "-";
      SolveOptions partition = options;
      partition.merge = MergeMethod::kNone;
      const Report r = solve_input(plan_args.file, partition, report_progress);
      const std::vector<FrontPoint> front =
          guard_speed_front(r, options, 8, 4, plan_args.progress ? report_progress : ProgressFn{});
      std::ostream null_stream(nullptr);
      std::ostream& out = quiet ? null_stream : dashes ? std::cerr : std::cout;
      out << "guardspeed front: " << r.path << " (" << size_text(r) << "; the paper's partition: "
          << r.guards_total << " guards at V_g*/V_e " << Up{r.speed_ratio} << ")\n";
      out << "  guards   V_g*/V_e   mobile   cells   reproduce with\n";
      char line[160];
      for (const FrontPoint& p : front) {
        std::snprintf(line, sizeof line, "  %6d   %8s   %6d   %5s   solve --max-speed-ratio %.17g%s\n", p.guards,
                      fixed_up(p.speed_ratio).c_str(), p.mobile,
                      p.static_cover || p.mixed ? "-" : std::to_string(p.cells).c_str(), p.cap,
                      p.static_cover ? "   (the static cover)" : p.mixed ? " --plan fewest   (a mixed plan)" : "");
        out << line;
      }
      if (!front_csv.empty()) write_output(front_csv, [&](std::ostream& o) { write_front_csv(front, o); });
      if (!front_json.empty())
        write_output(front_json,
                     [&](std::ostream& o) { write_front_json(r.path, front, r.guards_total, r.speed_ratio, o); });
      if (!front_svg.empty())
        write_output(front_svg,
                     [&](std::ostream& o) { write_front_svg(r.path, front, r.guards_total, r.speed_ratio, o); });
      commit_outputs();
      const bool all = std::all_of(front.begin(), front.end(), [](const FrontPoint& p) { return p.proved; });
      return all && r.handover.empty() ? 0 : kExitUnverified;
    }
    Report report;
    if (solve->parsed()) {
      std::vector<Report> reports = solve_input_plans(plan_args.file, options, report_progress);
      if (reports.size() > 1) {
        const std::vector<std::pair<std::string, std::string>> one_plan{{"--svg", svg_path}, {"--html", html_path}};
        for (const auto& [option, path] : one_plan)
          if (!path.empty())
            throw Error(plan_args.file + ": holds " + std::to_string(reports.size()) + " plans; " + option +
                        " draws one: pick it with --feature NAME (--json, --geojson and --gpkg hold them all)");
        if (!json_path.empty()) write_output(json_path, [&](std::ostream& o) { write_plans_json(reports, o, detail); });
        if (!geojson_path.empty())
          write_output(geojson_path, [&](std::ostream& o) { o << plans_to_geojson(reports).dump(1) << '\n'; });
        if (!gpkg_path.empty()) write_output(gpkg_path, [&](std::ostream& o) { write_gpkg(plans_to_geojson(reports), o); });
        commit_outputs();
        const bool taken = json_path == "-" || geojson_path == "-" || gpkg_path == "-";
        std::ostream null_stream(nullptr);
        if (!quiet) print_plans_summary(reports, json_path, taken ? std::cerr : std::cout);
        const bool all = std::all_of(reports.begin(), reports.end(), [](const Report& r) { return r.proved(); });
        return all ? 0 : kExitUnverified;
      }
      report = std::move(reports.front());
    } else {
      report = solve_input(plan_args.file, options, report_progress);
    }
    if (!json_path.empty()) write_output(json_path, [&](std::ostream& o) { write_json(report, o, detail); });
    if (!svg_path.empty()) write_output(svg_path, [&](std::ostream& o) { write_svg(report, o); });
    if (!geojson_path.empty()) write_output(geojson_path, [&](std::ostream& o) { write_geojson(report, o); });
    if (!gpkg_path.empty()) write_output(gpkg_path, [&](std::ostream& o) { write_gpkg(report_to_geojson(report), o); });
    if (!html_path.empty()) write_output(html_path, [&](std::ostream& o) { write_html(report, nullptr, o); });
    if (!certificate_path.empty())
      write_output(certificate_path,
                   [&](std::ostream& o) { write_certificate(report, options.verify_options.proof, o); });
    if (!simulate_cmd->parsed()) commit_outputs();
    const bool stdout_taken = json_path == "-" || svg_path == "-" || geojson_path == "-" || gpkg_path == "-" ||
                              certificate_path == "-" ||
                              html_path == "-" || sim_args.json == "-" || sim_args.html == "-";
    std::ostream null_stream(nullptr);
    std::ostream& out = quiet ? null_stream : stdout_taken ? std::cerr : std::cout;
    if (simulate_cmd->parsed()) {
      const int verdict = verdict_exit(report);
      const int sim = run_simulate(report, plan_args, sim_args, out);
      commit_outputs();
      return verdict ? verdict : sim;
    }
    if (verify->parsed()) {
      if (!quiet) print_verification(report, out);
    } else if (!quiet) {
      print_summary(report, json_path, svg_path, html_path, out);
    }
    return verdict_exit(report);
  } catch (const TimeLimitError& e) {
    outputs.discard();
    if (!g_finished.exchange(true))
      std::cerr << "guardspeed: error: " << one_line(e.what()) << "; nothing was written (exit 4)\n";
    return kExitTimeLimit;
  } catch (const Error& e) {
    std::cerr << "guardspeed: error: " << one_line(e.what()) << "\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "guardspeed: error: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "guardspeed: internal error: " << one_line(e.what()) << "\n";
    return kExitInternal;
  }
}
