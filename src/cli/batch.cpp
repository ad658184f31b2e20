#include "batch.h"

#include <fcntl.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "error.h"
#include "report/output_files.h"

namespace guardspeed::cli {

int usable_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return 1;
}

namespace {

struct Job {
  std::string file, name, json, err;
  pid_t pid = -1;
  int exit_code = -1;
  double ms = 0;
  std::chrono::steady_clock::time_point start;
};

std::string csv_field(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += "\"\"";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "\"";
}

}  // namespace

int run_batch(const BatchOptions& options, const std::string& self) {
  if (options.files.empty()) throw Error("batch: no floor plans given");
  if (options.out_dir.empty()) throw Error("batch needs --out DIR");
  if (options.jobs < 0 || options.jobs > 256) throw Error("-j must be between 1 and 256");
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (!std::filesystem::is_directory(options.out_dir)) throw Error(options.out_dir + ": cannot create the output folder");
  // summary.csv is opened before any plan is solved, and replaced whole at the end.
  OutputFiles summary;
  const std::string summary_path = (std::filesystem::path(options.out_dir) / "summary.csv").string();
  std::vector<InputFile> inputs;
  for (const std::string& f : options.files) inputs.push_back({"a floor plan", f});
  summary.add("summary.csv", summary_path, inputs);
  const int jobs = options.jobs > 0 ? options.jobs : usable_cpus();
  std::vector<Job> all;
  std::map<std::string, int> used;
  for (const std::string& f : options.files) {
    Job j;
    j.file = f;
    std::string stem = std::filesystem::path(f).filename().string();
    for (const char* ext : {".xz", ".pol", ".poly", ".wkt", ".geojson", ".json", ".csv", ".graphml"})
      if (stem.size() > std::string(ext).size() && stem.compare(stem.size() - std::string(ext).size(), std::string::npos, ext) == 0)
        stem.resize(stem.size() - std::string(ext).size());
    const int k = used[stem]++;
    j.name = k ? stem + "-" + std::to_string(k + 1) : stem;
    j.json = (std::filesystem::path(options.out_dir) / (j.name + ".json")).string();
    j.err = (std::filesystem::path(options.out_dir) / ("." + j.name + ".err")).string();
    all.push_back(std::move(j));
  }
  std::size_t next = 0, done = 0;
  int running = 0, failed = 0;
  std::map<pid_t, std::size_t> by_pid;
  const auto start = [&](std::size_t i) {
    Job& j = all[i];
    std::vector<std::string> words{self, "solve", j.file, "--json", j.json, "-q"};
    // One thread per worker process unless the solve options say otherwise (the processes
    // already fill the cores).
    if (std::find(options.solve_args.begin(), options.solve_args.end(), "--threads") == options.solve_args.end())
      words.insert(words.end(), {"--threads", "1"});
    words.insert(words.end(), options.solve_args.begin(), options.solve_args.end());
    j.start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid < 0) throw Error("batch: cannot start a worker process");
    if (pid == 0) {
      const int err = open(j.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int null = open("/dev/null", O_RDWR);
      if (err >= 0) dup2(err, 2);
      if (null >= 0) {
        dup2(null, 0);
        dup2(null, 1);
      }
      std::vector<char*> argv;
      for (std::string& w : words) argv.push_back(w.data());
      argv.push_back(nullptr);
      execv(self.c_str(), argv.data());
      _exit(127);
    }
    j.pid = pid;
    by_pid[pid] = i;
    ++running;
  };
  while (done < all.size()) {
    while (running < jobs && next < all.size()) start(next++);
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw Error("batch: lost a worker process");
    const auto it = by_pid.find(pid);
    if (it == by_pid.end()) continue;
    Job& j = all[it->second];
    j.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    j.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - j.start).count();
    failed += j.exit_code != 0;
    --running;
    ++done;
    // One line that updates itself on a terminal; a line every tenth of the way in a log.
    const bool tty = isatty(2);
    if (tty || done == all.size() || done % std::max<std::size_t>(1, all.size() / 10) == 0)
      std::cerr << (tty ? "\r" : "") << "guardspeed batch: " << done << " / " << all.size() << " done (" << failed
                << " not proved or failed)" << (tty && done < all.size() ? "" : "\n") << std::flush;
  }
  std::ostringstream csv;
  csv << "file,report,exit_code,error,n,guards,partition_guards,speed_ratio,guard_speed,pieces,cells,proved,failed,"
         "unproved,handover,ms\n";
  for (const Job& j : all) {
    std::string error;
    {
      std::ifstream e(j.err);
      std::getline(e, error);
    }
    std::filesystem::remove(j.err, ec);
    csv << csv_field(j.file) << ',' << csv_field(j.exit_code == 1 || j.exit_code >= 3 ? "" : j.json) << ','
        << j.exit_code << ',' << csv_field(error) << ',';
    nlohmann::json r;
    bool have = false;
    if (j.exit_code == 0 || j.exit_code == 2) {
      std::ifstream in(j.json);
      try {
        in >> r;
        have = true;
      } catch (const std::exception&) {
      }
    }
    if (have) {
      csv << r["input"]["n"] << ',' << r["guards_total"] << ',' << r["partition_guards_total"] << ',' << r["speed_ratio"]
          << ',' << r["guard_speed"] << ',' << r["pieces"].size() << ',' << (r.contains("cells") ? r["cells"].size() : 0)
          << ',' << r["verification"]["proved"] << ',' << r["verification"]["failed"] << ','
          << r["verification"]["unproved"] << ','
          << csv_field(r["verification"]["handover"].is_string() ? r["verification"]["handover"].get<std::string>() : "")
          << ',';
    } else {
      csv << ",,,,,,,,,,,";
    }
    csv << j.ms << '\n';
  }
  summary.write(summary_path, [&](std::ostream& o) { o << csv.str(); });
  summary.commit();
  return failed;
}

}  // namespace guardspeed::cli
