// guardspeed command line: the only place that prints and exits.
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>

#include "error.h"
#include "io/read_polygon.h"
#include "partition.h"
#include "pipeline.h"
#include "plan_guards.h"
#include "write_json.h"
#include "write_svg.h"

namespace {

using namespace guardspeed;

constexpr int kExitBadInput = 1;
constexpr int kExitInternal = 3;

/// Writes to `path`, or to stdout for "-".
template <class Writer>
void write_output(const std::string& path, Writer&& writer) {
  if (path == "-") {
    writer(std::cout);
    return;
  }
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot write output file");
  writer(out);
  if (!out) throw Error(path + ": write failed");
}

void print_summary(const Report& r, const std::string& json_path, const std::string& svg_path,
                   std::ostream& out) {
  int counts[3] = {0, 0, 0}, mobile_guards = 0, leftover = 0;
  for (std::size_t k = 0; k < r.plans.size(); ++k) {
    ++counts[static_cast<int>(r.plans[k].plan)];
    leftover += r.partition.pieces[k].leftover;
    for (const Guard& g : r.plans[k].guards) mobile_guards += g.kind == GuardKind::kMobile;
  }
  out << "guardspeed solve: " << r.path << " (" << format_name(r.format) << ", n = " << r.polygon.size()
      << " vertices)\n";
  out << "  guards: " << r.guards_total << "   (floor(n/3) = " << r.chvatal_bound << ")\n";
  if (mobile_guards == 0) {
    out << "  guard speed: 0 (every guard is static)\n";
  } else {
    out << "  guard speed: V_g* = " << r.speed_ratio * r.evader_speed << "  (V_g*/V_e = " << r.speed_ratio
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
      out << "  joint program: V_g*/V_e " << fixed << " with the fixed roadmap -> " << r.speed_ratio
          << " with hubs and spoke ends moved\n";
    int unsolved = 0;
    for (const auto& ms : r.mobile)
      for (const MobilePlan& m : ms) unsolved += m.speed.status != solvers::SolveStatus::kOptimal;
    if (unsolved)
      out << "  warning: the solver did not reach a verified optimum on " << unsolved
          << " piece(s); see solver_status in the JSON report\n";
  }
  out << "  pieces: " << r.plans.size() << "   static " << counts[0] << ", mobile " << counts[1]
      << ", split 9-gons " << counts[2] << (leftover ? ", one leftover" : "") << "\n";
  if (!json_path.empty() && json_path != "-") out << "  json: " << json_path << "\n";
  if (!svg_path.empty() && svg_path != "-") out << "  svg:  " << svg_path << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"guardspeed: how fast must guards move to keep an intruder in sight in a floor plan"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "guardspeed 0.1.0");

  std::string file, json_path, svg_path, format, rule = "hybrid", solver = "closed-form", roadmap = "exact";
  double evader_speed = 1.0;
  bool quiet = false, progress = false;
  CLI::App* solve = app.add_subcommand(
      "solve", "Partition a floor plan into pieces, plan a guard for each, report JSON/SVG");
  solve->add_option("FILE", file,
                    "Floor plan: .pol (AGPLIB), .poly (CGAL), .wkt, .geojson/.json, .csv (y down), "
                    ".graphml[.xz]")
      ->required();
  solve->add_option("--evader-speed", evader_speed, "Intruder's top speed V_e (> 0, default 1)");
  solve->add_option("--json", json_path, "Write the JSON report here ('-' for stdout)");
  solve->add_option("--svg", svg_path, "Write the SVG picture here ('-' for stdout)");
  solve->add_option("--format", format, "Input format, overriding the extension: pol, poly, wkt, "
                                        "geojson, csv, graphml");
  solve->add_option("--partition-rule", rule,
                    "Diagonal rule: hybrid (default, linear), fewest-arcs (O'Rourke, quadratic), "
                    "leaf-rooted (can reach floor(n/3); for study)");
  solve->add_option("--solver", solver,
                    "Speed program solver: closed-form (default, exact optimum), ipopt, nlopt-slsqp, "
                    "nlopt-cobyla, nlopt-ccsaq, nlopt-auglag");
  double ompl_budget = 0.1;
  unsigned seed = 1;
  solve->add_option("--roadmap", roadmap,
                    "Roadmap builder: exact (default: geodesic legs), or an OMPL planner for comparison: "
                    "prmstar, lazyprmstar, rrtstar, informedrrtstar, bitstar, fmtstar");
  solve->add_option("--ompl-budget", ompl_budget, "Planning time per leg for OMPL builders, seconds (default 0.1)");
  solve->add_option("--seed", seed, "Random seed for OMPL builders (default 1)");
  bool joint = false;
  solve->add_flag("--joint", joint,
                  "Also solve the joint program: hub and spoke ends move inside their regions (Ipopt, "
                  "cross-checked with NLopt; verified exactly, never worse than the fixed roadmap)");
  solve->add_flag("--quiet,-q", quiet, "Do not print the summary");
  solve->add_flag("--progress", progress, "Report each stage on stderr (automatic for n >= 20000)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "guardspeed: error: " << e.what() << " (see guardspeed --help)\n";
    return kExitBadInput;
  }

  try {
    SolveOptions options;
    options.evader_speed = evader_speed;
    options.rule = parse_partition_rule(rule);
    options.solver = solvers::parse_solver_name(solver);
    if (roadmap != "exact") {
      if (!(ompl_budget > 0) || ompl_budget > 3600) throw Error("--ompl-budget must be in (0, 3600] seconds");
      options.ompl = roadmap::OmplOptions{roadmap::parse_ompl_planner(roadmap), ompl_budget, seed};
    }
    if (!format.empty()) options.format = parse_format_name(format);
    check_options(options);
    if (progress) options.progress_min_vertices = 0;
    options.joint = joint;
    ProgressFn report_progress = [](const std::string& message) { std::cerr << "guardspeed: " << message << "\n"; };
    Report report = solve_file(file, options, report_progress);
    if (!json_path.empty()) write_output(json_path, [&](std::ostream& o) { write_json(report, o); });
    if (!svg_path.empty()) write_output(svg_path, [&](std::ostream& o) { write_svg(report, o); });
    const bool stdout_taken = json_path == "-" || svg_path == "-";
    if (!quiet) print_summary(report, json_path, svg_path, stdout_taken ? std::cerr : std::cout);
    return 0;
  } catch (const Error& e) {
    std::cerr << "guardspeed: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "guardspeed: error: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "guardspeed: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
