#pragma once
// `guardspeed batch`: many floor plans, one `guardspeed solve` process each, N at a time, a
// report per plan and one summary row per plan (a plan that fails is a row, not a stop).
#include <string>
#include <vector>

namespace guardspeed::cli {

struct BatchOptions {
  std::vector<std::string> files;
  std::string out_dir;
  int jobs = 0;  ///< 0: the CPUs this process may use
  /// Passed to every `solve`: planning options as command-line words.
  std::vector<std::string> solve_args;
  /// Skip plans whose report is already in out_dir (a complete report: outputs are atomic), and
  /// keep their rows.
  bool resume = false;
  /// Also write out_dir/<name>.svg, .geojson and .html (the viewer) per plan.
  bool svg = false, geojson = false, html = false;
};

/// The floor plans listed in `list` ("-": standard input): one path per line; blank lines and
/// lines starting with '#' are skipped. Relative paths are taken from the current folder.
std::vector<std::string> read_file_list(const std::string& list);

/// The CPUs this process may run on (its affinity mask), at least 1.
int usable_cpus();

/// Runs the batch; writes out_dir/<name>.json per plan and out_dir/summary.csv. An existing
/// summary.csv keeps its rows for other plans (a plan solved again replaces its row), so a long
/// list can be run in chunks into one folder. Returns the number of plans whose solve did not
/// exit 0 (this run's, and the resumed ones').
int run_batch(const BatchOptions& options, const std::string& self);

/// The progress line after `ran` of `total` plans (`failed` of them not proved or failed),
/// `elapsed` seconds in: with a bar for a terminal, and the time left at this run's pace.
std::string progress_line(std::size_t ran, std::size_t total, int failed, double elapsed, bool bar);

}  // namespace guardspeed::cli
