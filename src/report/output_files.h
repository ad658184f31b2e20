#pragma once
/// @file output_files.h
/// Output files written whole or not at all. Each output is opened, before any work, as an
/// anonymous temporary file in its target's folder (Linux O_TMPFILE; a hidden named file where the
/// file system has no O_TMPFILE), so a missing or read-only folder, a full quota or a target that
/// is a folder or a FIFO is found at once. The report is written into it; only when every output
/// of the run is written, flushed and synced are they renamed over their targets, one by one. On
/// an error, a signal (SIGINT, SIGTERM, SIGHUP, with the handlers installed) or SIGKILL the old
/// targets keep their bytes and no temporary file is left (a named fallback file is removed by the
/// handlers; only SIGKILL can leave one).
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

namespace guardspeed {

/// A file the run reads: what names it ("the floor plan", "--path") and its path.
struct InputFile {
  std::string what, path;
};

/// The outputs of one run. "-" is standard output, written at once and not atomic.
class OutputFiles {
 public:
  OutputFiles();
  ~OutputFiles();  ///< discards every output not committed
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  /// Checks `path` as an output of `option` and opens its temporary file. Refused with Error (one
  /// line, naming the path): a second "-", a path given twice, a path that is any of `inputs`, a
  /// target that is a folder, a FIFO, a device or a socket, a read-only target, a folder that is
  /// missing, not a folder or not writable. An empty path is ignored.
  void add(const std::string& option, const std::string& path, const std::vector<InputFile>& inputs);
  /// Writes the output added as `path` through `writer` (at once for "-"). Throws Error naming the
  /// path on a failed write (a full disk); nothing is committed then.
  void write(const std::string& path, const std::function<void(std::ostream&)>& writer);
  /// Renames every written output over its target, then sets `*done` (under
  /// output_commit_mutex). Throws Error naming what was and was not renamed if a rename fails (the
  /// outputs before it are in place, the others unchanged).
  void commit(std::atomic<bool>* done = nullptr);
  /// Discards every uncommitted output (the targets keep their bytes).
  void discard();
  /// True when `path` was added (and is not "-").
  bool has(const std::string& path) const;

 private:
  struct Output;
  std::vector<std::unique_ptr<Output>> outputs_;
  bool stdout_taken_ = false;
};

/// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove the named temporary files of every
/// OutputFiles not yet committed, then end the process by the same signal.
void install_output_signal_handlers();

/// Removes those named temporary files now (async-signal-safe), before an _exit.
void remove_pending_output_files();

/// Held while outputs are renamed over their targets: whoever ends the process from another
/// thread (the time limit's watchdog) takes it first, so that a run's outputs are all renamed or
/// none is.
std::mutex& output_commit_mutex();

/// True when `a` and `b` name the same file (the same inode if both exist, else the same path).
bool same_file(const std::string& a, const std::string& b);

}  // namespace guardspeed
