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
};

/// The CPUs this process may run on (its affinity mask), at least 1.
int usable_cpus();

/// Runs the batch; writes out_dir/<name>.json per plan and out_dir/summary.csv. Returns the
/// number of plans whose solve did not exit 0.
int run_batch(const BatchOptions& options, const std::string& self);

}  // namespace guardspeed::cli
