#include "batch.h"

#include <fcntl.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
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
  std::string file, name, json, svg, geojson, html;
  bool resumed = false;
  pid_t pid = -1;
  int err = -1;  ///< the worker's stderr: an anonymous file, so a killed batch leaves nothing behind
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

/// The fields of one CSV line as csv_field writes them (quotes, doubled quotes inside).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

constexpr const char* kHeader =
    "file,report,exit_code,error,n,guards,partition_guards,speed_ratio,guard_speed,pieces,cells,proved,failed,"
    "unproved,handover,ms";

/// The summary row of a plan from its report (everything but the file, the exit code, the error
/// and the time).
std::string report_fields(const nlohmann::json& r) {
  std::ostringstream csv;
  csv << r["input"]["n"] << ',' << r["guards_total"] << ',' << r["partition_guards_total"] << ',' << r["speed_ratio"]
      << ',' << r["guard_speed"] << ',' << r["pieces"].size() << ',' << (r.contains("cells") ? r["cells"].size() : 0)
      << ',' << r["verification"]["proved"] << ',' << r["verification"]["failed"] << ','
      << r["verification"]["unproved"] << ','
      << csv_field(r["verification"]["handover"].is_string() ? r["verification"]["handover"].get<std::string>() : "")
      << ',';
  return csv.str();
}

/// Whether a plan's report says it is proved (every piece, and the hand-over).
bool report_proved(const nlohmann::json& r) {
  const nlohmann::json& v = r["verification"];
  return v["failed"] == 0 && v["unproved"] == 0 && v["skipped"] == 0 && v["handover"] == "proved";
}

/// The plans of a report with their summary keys: the report itself under `file`, or for a file
/// of many plans each plan under "FILE#PLAN".
std::vector<std::pair<std::string, nlohmann::json>> plan_reports(const nlohmann::json& r, const std::string& file) {
  std::vector<std::pair<std::string, nlohmann::json>> out;
  if (r.value("schema", "") != "guardspeed-plans/1") {
    out.emplace_back(file, r);
    return out;
  }
  for (const nlohmann::json& one : r["plans"])
    out.emplace_back(file + "#" + one["input"].value("plan", std::string()), one);
  return out;
}

/// The report at `path` when it is a complete guardspeed report of `file`, else null.
nlohmann::json finished_report(const std::string& path, const std::string& file) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    nlohmann::json r;
    in >> r;
    const std::string schema = r.value("schema", "");
    if (schema != "guardspeed-report/1" && schema != "guardspeed-plans/1") return nullptr;
    std::error_code ec;
    const std::string was = r["input"]["path"].get<std::string>();
    if (was != file && !std::filesystem::equivalent(was, file, ec)) return nullptr;
    return r;
  } catch (const std::exception&) {
    return nullptr;
  }
}

}  // namespace

std::vector<std::string> read_file_list(const std::string& list) {
  std::ifstream file;
  if (list != "-") {
    file.open(list);
    if (!file) throw Error(list + ": cannot open the list of floor plans");
  }
  std::istream& in = list == "-" ? std::cin : file;
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    const std::size_t b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line[b] == '#') continue;
    out.push_back(line.substr(b));
  }
  if (in.bad()) throw Error((list == "-" ? std::string("<stdin>") : list) + ": cannot read the list of floor plans");
  return out;
}

namespace {

/// The first line written to the file `fd` (from its start), at most 4096 bytes.
std::string first_line(int fd) {
  if (fd < 0) return "";
  std::string text(4096, '\0');
  const ssize_t got = pread(fd, text.data(), text.size(), 0);
  text.resize(got > 0 ? static_cast<std::size_t>(got) : 0);
  return text.substr(0, text.find('\n'));
}

/// Seconds since `t`.
double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// "1:05:09", "4:07" or "12 s".
std::string duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld s", s);
  return buf;
}

}  // namespace

std::string progress_line(std::size_t ran, std::size_t total, int failed, double elapsed, bool bar) {
  std::string line = "guardspeed batch: ";
  if (bar) {
    constexpr int kWidth = 24;
    const int filled = total ? static_cast<int>(kWidth * ran / total) : kWidth;
    line += "[" + std::string(filled, '#') + std::string(kWidth - filled, '.') + "] ";
  }
  line += std::to_string(ran) + " / " + std::to_string(total) + " done, " + std::to_string(failed) +
          " not proved or failed";
  if (ran < total && ran > 0) line += ", about " + duration_text(elapsed / ran * (total - ran)) + " left";
  else if (ran == total) line += ", in " + duration_text(elapsed);
  return line;
}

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
  // The rows already there (an earlier chunk of the list, or the run being resumed), by file.
  std::vector<std::pair<std::string, std::string>> old_rows;
  {
    std::ifstream in(summary_path);
    std::string line;
    if (in && std::getline(in, line) && line == kHeader)
      while (std::getline(in, line))
        if (!line.empty()) old_rows.emplace_back(csv_fields(line)[0], line);
  }
  std::map<std::string, const std::string*> old_by_file;
  for (const auto& [f, row] : old_rows) old_by_file.emplace(f, &row);
  const auto old_row = [&](const std::string& file) -> const std::string* {
    const auto it = old_by_file.find(file);
    return it == old_by_file.end() ? nullptr : it->second;
  };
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
    if (options.svg) j.svg = (std::filesystem::path(options.out_dir) / (j.name + ".svg")).string();
    if (options.geojson) j.geojson = (std::filesystem::path(options.out_dir) / (j.name + ".geojson")).string();
    if (options.html) j.html = (std::filesystem::path(options.out_dir) / (j.name + ".html")).string();
    j.resumed = options.resume && !finished_report(j.json, f).is_null() &&
                (j.svg.empty() || std::filesystem::exists(j.svg)) &&
                (j.geojson.empty() || std::filesystem::exists(j.geojson)) &&
                (j.html.empty() || std::filesystem::exists(j.html));
    all.push_back(std::move(j));
  }
  std::size_t resumed = 0;
  for (const Job& j : all) resumed += j.resumed;
  if (resumed) std::cerr << "guardspeed batch: resuming: " << resumed << " of " << all.size() << " plans already done\n";
  std::size_t next = 0, done = 0;
  int running = 0, failed = 0;
  std::map<pid_t, std::size_t> by_pid;
  const auto start = [&](std::size_t i) {
    Job& j = all[i];
    std::vector<std::string> words{self, "solve", j.file, "--json", j.json, "-q"};
    if (!j.svg.empty()) words.insert(words.end(), {"--svg", j.svg});
    if (!j.geojson.empty()) words.insert(words.end(), {"--geojson", j.geojson});
    if (!j.html.empty()) words.insert(words.end(), {"--html", j.html});
    // One thread per worker process unless the solve options say otherwise (the processes
    // already fill the cores).
    if (std::find(options.solve_args.begin(), options.solve_args.end(), "--threads") == options.solve_args.end())
      words.insert(words.end(), {"--threads", "1"});
    words.insert(words.end(), options.solve_args.begin(), options.solve_args.end());
    j.start = std::chrono::steady_clock::now();
    // The worker's error line goes to a file with no name (O_TMPFILE in the output folder, else an
    // unlinked one in /tmp), read back when it ends.
    j.err = open(options.out_dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (j.err < 0) {
      char name[] = "/tmp/guardspeed-batch-XXXXXX";
      j.err = mkostemp(name, O_CLOEXEC);
      if (j.err >= 0) unlink(name);
    }
    const pid_t pid = fork();
    if (pid < 0) throw Error("batch: cannot start a worker process");
    if (pid == 0) {
      const int err = j.err;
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
  // Resumed plans are done already: their rows come from the old summary, else from the report.
  for (Job& j : all)
    if (j.resumed) ++done;
  const std::size_t to_run = all.size() - done;
  std::size_t ran = 0;
  const auto batch_start = std::chrono::steady_clock::now();
  while (done < all.size()) {
    while (running < jobs && next < all.size()) {
      if (all[next].resumed) {
        ++next;
        continue;
      }
      start(next++);
    }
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
    ++ran;
    // A bar that updates itself on a terminal; a line every tenth of the way in a log. Time left:
    // this run's mean time per plan so far, times the plans left.
    const bool tty = isatty(2);
    if (tty || ran == to_run || ran % std::max<std::size_t>(1, to_run / 10) == 0)
      std::cerr << (tty ? "\r" : "") << progress_line(ran, to_run, failed, seconds_since(batch_start), tty)
                << (tty && ran < to_run ? "" : "\n") << std::flush;
  }
  // This run's rows replace the old ones of the same plans; the others stay, in their order.
  std::vector<std::pair<std::string, std::string>> rows;
  for (const Job& j : all) {
    std::ostringstream csv;
    if (j.resumed) {
      if (const std::string* row = old_row(j.file)) {
        rows.emplace_back(j.file, *row);
        failed += csv_fields(*row).size() > 2 && csv_fields(*row)[2] != "0";
        continue;
      }
      const nlohmann::json r = finished_report(j.json, j.file);
      for (const auto& [key, one] : plan_reports(r, j.file)) {
        const bool proved = report_proved(one);
        failed += !proved;
        std::ostringstream row;
        row << csv_field(key) << ',' << csv_field(j.json) << ',' << (proved ? 0 : 2) << ",\"\"," << report_fields(one);
        rows.emplace_back(key, row.str());
      }
      continue;
    }
    std::string error = first_line(j.err);
    if (j.err >= 0) close(j.err);
    csv << csv_field(j.file) << ',' << csv_field(j.exit_code == 1 || j.exit_code >= 3 ? "" : j.json) << ','
        << j.exit_code << ',' << csv_field(error) << ',';
    const nlohmann::json r = j.exit_code == 0 || j.exit_code == 2 ? finished_report(j.json, j.file) : nlohmann::json();
    if (!r.is_null() && r.value("schema", "") == "guardspeed-plans/1") {
      // A file of many plans: a row each, "FILE#PLAN", its own verdict, the file's time shared.
      const auto plans = plan_reports(r, j.file);
      for (const auto& [key, one] : plans) {
        const bool proved = report_proved(one);
        std::ostringstream row;
        row << csv_field(key) << ',' << csv_field(j.json) << ',' << (proved ? 0 : 2) << ",\"\"," << report_fields(one)
            << j.ms / static_cast<double>(plans.size());
        rows.emplace_back(key, row.str());
      }
      continue;
    }
    csv << (r.is_null() ? std::string(",,,,,,,,,,,") : report_fields(r)) << j.ms;
    rows.emplace_back(j.file, csv.str());
  }
  std::ostringstream csv;
  csv << kHeader << '\n';
  // The first of this run's rows for each file (a file listed twice has two).
  std::map<std::string, std::size_t> mine;
  for (std::size_t i = 0; i < rows.size(); ++i) mine.emplace(rows[i].first, i);
  std::vector<char> used_row(rows.size(), 0);
  for (const auto& [file, row] : old_rows) {
    const auto it = mine.find(file);
    if (it == mine.end()) {
      csv << row << '\n';
    } else if (!used_row[it->second]) {
      csv << rows[it->second].second << '\n';
      used_row[it->second] = 1;
    }
  }
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (!used_row[i]) csv << rows[i].second << '\n';
  summary.write(summary_path, [&](std::ostream& o) { o << csv.str(); });
  summary.commit();
  return failed;
}

}  // namespace guardspeed::cli
