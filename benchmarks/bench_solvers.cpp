// bench_solvers: the speed program of every mobile piece of the shared polygons, solved by the
// closed form, Ipopt and each NLopt algorithm, all in this one run: how many agree with the
// closed form to 1e-6 relative, their statuses, and the time per program.
//
// usage: bench_solvers [--csv FILE]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "bench_data.h"
#include "pipeline.h"
#include "speed_program.h"

namespace {

using namespace guardspeed;
using Clock = std::chrono::steady_clock;

const char* kFiles[] = {
    "agplib/min-50-1.pol", "agplib/min-100-1.pol", "agplib/min-200-1.pol", "agplib/random-200-1.pol",
    "agplib/random-500-1.pol", "agplib/random-1000-1.pol", "agplib/random-2500-1.pol",
    "agplib/randsimple-200-1.pol", "agplib/randsimple-500-1.pol", "agplib/randsimple-1000-1.pol",
    "agplib/randsimple-2500-1.pol", "agplib/randvon-500-1.pol", "agplib/randvon-2000-1.pol",
    "agplib/vonkoch-500-1.pol", "agplib/StSerninH.pol", "ipa_csv/mei-5.csv", "office_like/simple_1600_1.graphml.xz",
    "sbd_cgal_poly/srpg_iso0000245.poly", "sbd_cgal_poly/srpg_octa0000117.poly"};

}  // namespace

int main(int argc, char** argv) {
  guardspeed::bench::require_data("bench_solvers");
  std::string csv_path;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--csv") && i + 1 < argc) {
      csv_path = argv[++i];
    } else {
      std::cerr << "usage: bench_solvers [--csv FILE]\n";
      return 1;
    }
  }
  SolveOptions paper_plan;  // the programs as planned, before verification re-plans any
  paper_plan.verify = false;
  std::vector<solvers::SpeedProgram> programs;
  std::vector<double> exact;
  for (const char* f : kFiles) {
    std::cerr << "bench_solvers: planning " << f << "\n";
    const Report r = solve_file(std::string(GUARDSPEED_DATA_DIR) + "/" + f, paper_plan);
    for (const auto& ms : r.mobile)
      for (const MobilePlan& m : ms) {
        programs.push_back(m.program);
        exact.push_back(m.closed_form_ratio);
      }
  }
  std::map<int, int> spoke_counts;
  for (const auto& p : programs) ++spoke_counts[p.size()];
  std::printf("%zu programs (spokes: ", programs.size());
  for (const auto& [s, c] : spoke_counts) std::printf("%d x%d ", c, s);
  std::printf(")\n\n%-14s %6s %8s %10s %9s %9s %11s %11s %8s\n", "solver", "agree", "optimal", "not-conv",
              "violated", "failed", "median us", "total ms", "vs c-f");
  struct Row {
    std::string name;
    int agree = 0, counts[4] = {0, 0, 0, 0};
    double median_us = 0, total_ms = 0, worst_rel = 0;
  };
  std::vector<Row> rows;
  double closed_total = 0;
  for (solvers::SolverKind k :
       {solvers::SolverKind::kClosedForm, solvers::SolverKind::kIpopt, solvers::SolverKind::kNloptSlsqp,
        solvers::SolverKind::kNloptCobyla, solvers::SolverKind::kNloptCcsaq, solvers::SolverKind::kNloptAuglag}) {
    Row row;
    row.name = solvers::solver_name(k);
    std::vector<double> times;
    for (std::size_t i = 0; i < programs.size(); ++i) {
      // Best of 3 for the fast solvers; one run is enough once a solve takes milliseconds.
      double best = 1e300;
      solvers::SpeedSolution s;
      for (int rep = 0; rep < 3; ++rep) {
        const auto t0 = Clock::now();
        s = solvers::solve_speed(programs[i], k);
        const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
        best = std::min(best, us);
        if (us > 2000) break;
      }
      times.push_back(best);
      ++row.counts[static_cast<int>(s.status)];
      const double rel = std::fabs(s.ratio - exact[i]) / exact[i];
      row.worst_rel = std::max(row.worst_rel, rel);
      row.agree += rel <= 1e-6;
    }
    std::sort(times.begin(), times.end());
    row.median_us = times[times.size() / 2];
    for (double t : times) row.total_ms += t / 1000;
    if (k == solvers::SolverKind::kClosedForm) closed_total = row.total_ms;
    std::printf("%-14s %6d %8d %10d %9d %9d %11.2f %11.2f %7.0fx\n", row.name.c_str(), row.agree, row.counts[0],
                row.counts[1], row.counts[2], row.counts[3], row.median_us, row.total_ms, row.total_ms / closed_total);
    rows.push_back(row);
  }
  std::printf("\nagree: |ratio - closed form| <= 1e-6 relative; statuses as checked by guardspeed (a point\n"
              "that breaks a constraint is 'violated' whatever the solver said); times per program, best of\n"
              "up to 3 runs; vs c-f: total time over the closed form's.\n");
  for (const Row& r : rows) std::printf("worst relative error %-14s %.3g\n", r.name.c_str(), r.worst_rel);
  if (!csv_path.empty()) {
    std::ofstream csv(csv_path);
    csv << "solver,programs,agree,optimal,not_converged,violated,failed,median_us,total_ms,worst_rel\n";
    for (const Row& r : rows)
      csv << r.name << ',' << programs.size() << ',' << r.agree << ',' << r.counts[0] << ',' << r.counts[1] << ','
          << r.counts[2] << ',' << r.counts[3] << ',' << r.median_us << ',' << r.total_ms << ',' << r.worst_rel << '\n';
  }
  return 0;
}
