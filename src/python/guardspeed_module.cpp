// The compiled module `guardspeed._guardspeed` under the pure-Python package `guardspeed`
// (src/python/guardspeed/__init__.py): solve a floor plan file or a list of points; the report
// comes back as the same dict the JSON report holds. Errors in the input raise ValueError.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <optional>
#include <string>

#include "error.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"
#include "merge/merge_cells.h"
#include "partition/partition.h"
#include "pipeline.h"
#include "stop.h"
#include "report/write_json.h"
#include "version.h"

namespace py = pybind11;
using namespace guardspeed;

namespace {

py::object to_python(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::null: return py::none();
    case nlohmann::ordered_json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::ordered_json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::ordered_json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::ordered_json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::ordered_json::value_t::array: {
      py::list out;
      for (const auto& v : j) out.append(to_python(v));
      return std::move(out);
    }
    case nlohmann::ordered_json::value_t::object: {
      py::dict out;
      for (auto it = j.begin(); it != j.end(); ++it) out[py::str(it.key())] = to_python(it.value());
      return std::move(out);
    }
    default: return py::none();
  }
}

SolveOptions options_from(double evader_speed, const std::string& merge, std::optional<double> max_speed_ratio,
                          const std::string& partition_rule, bool verify, const std::string& plan,
                          std::optional<double> time_limit) {
  SolveOptions o;
  if (time_limit) o.time_limit_seconds = *time_limit;
  o.plan = parse_plan_choice(plan);
  o.evader_speed = evader_speed;
  if (partition_rule == "best")
    o.best_rule = true;
  else
    o.rule = parse_partition_rule(partition_rule);
  o.verify = verify;
  o.merge = verify ? parse_merge_method(merge) : MergeMethod::kNone;
  o.max_speed_ratio = max_speed_ratio;
  check_options(o);
  return o;
}

/// Runs `solve` (a callable that owns its data and returns the result as JSON) on a worker thread with a StopToken for the time
/// limit, while the calling thread, the GIL released, waits and runs Python's signal handlers every
/// 50 ms: Ctrl-C cancels the run and raises KeyboardInterrupt at once. The cancelled worker stops at
/// its next check (waited for up to 2 s, then left to finish alone: it holds no Python object).
/// Errors: bad input ValueError, the time limit TimeoutError.
template <class F>
py::object guarded(const SolveOptions& options, F solve) {
  struct State {
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    std::optional<nlohmann::ordered_json> result;
    std::exception_ptr error;
    StopToken token;
    explicit State(double seconds) : token(seconds) {}
  };
  std::shared_ptr<State> state;
  try {
    state = std::make_shared<State>(options.time_limit_seconds);
  } catch (const Error& e) {
    throw py::value_error(one_line(e.what()));
  }
  bool interrupted = false;
  {
    const py::gil_scoped_release release;
    std::thread worker([state, solve = std::move(solve)]() mutable {
      const StopScope scope(&state->token);
      std::optional<nlohmann::ordered_json> result;
      std::exception_ptr error;
      try {
        result = solve();
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(state->mutex);
      state->result = std::move(result);
      state->error = error;
      state->done = true;
      state->finished.notify_all();
    });
    for (;;) {
      std::unique_lock<std::mutex> lock(state->mutex);
      if (state->finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return state->done; })) break;
      lock.unlock();
      {
        const py::gil_scoped_acquire gil;
        interrupted = PyErr_CheckSignals() != 0;
      }
      if (interrupted) {
        state->token.cancel();
        lock.lock();
        state->finished.wait_for(lock, std::chrono::seconds(2), [&] { return state->done; });
        break;
      }
    }
    bool done;
    {
      const std::lock_guard<std::mutex> lock(state->mutex);
      done = state->done;
    }
    if (done) worker.join();
    else worker.detach();
  }
  if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt its handler raised
  try {
    if (state->error) std::rethrow_exception(state->error);
    return to_python(*state->result);
  } catch (const TimeLimitError& e) {
    PyErr_SetString(PyExc_TimeoutError, one_line(e.what()).c_str());
    throw py::error_already_set();
  } catch (const Cancelled&) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  } catch (const Error& e) {
    throw py::value_error(one_line(e.what()));
  }
}

}  // namespace

PYBIND11_MODULE(_guardspeed, m) {
  m.doc() = "guardspeed's compiled core; import the package `guardspeed` instead";
  m.attr("__version__") = GUARDSPEED_VERSION;
  m.def(
      "solve",
      [](const std::string& path, double evader_speed, const std::string& merge, std::optional<double> max_speed_ratio,
         const std::string& partition_rule, bool verify, std::optional<std::string> format, const std::string& plan,
         std::optional<double> time_limit, std::optional<int> threads, const std::string& units, const std::string& crs,
         const std::string& layer, const std::string& feature, const std::string& name_field, bool many) {
        SolveOptions o;
        try {
          o = options_from(evader_speed, merge, max_speed_ratio, partition_rule, verify, plan, time_limit);
          if (format) o.format = parse_format_name(*format);
          if (threads) o.threads = *threads;
          o.units = units;
          o.crs = crs;
          o.input = {layer, feature, name_field, ""};
          check_options(o);
        } catch (const Error& e) {
          throw py::value_error(one_line(e.what()));
        }
        if (many)
          return guarded(o, [path, o] {
            nlohmann::ordered_json all = nlohmann::ordered_json::array();
            for (const Report& r : solve_file_plans(path, o)) all.push_back(report_to_json(r));
            return all;
          });
        return guarded(o, [path, o] { return report_to_json(solve_file(path, o)); });
      },
      py::arg("path"), py::arg("evader_speed") = 1.0, py::arg("merge") = "optimal",
      py::arg("max_speed_ratio") = py::none(), py::arg("partition_rule") = "hybrid", py::arg("verify") = true,
      py::arg("format") = py::none(), py::arg("plan") = "auto", py::arg("time_limit") = py::none(),
      py::arg("threads") = py::none(), py::arg("units") = "", py::arg("crs") = "", py::arg("layer") = "",
      py::arg("feature") = "", py::arg("name_field") = "", py::arg("many") = false,
      "Plans and proves the floor plan in `path` (pol, poly, wkt, geojson, csv, graphml[.xz]); returns the "
      "report as a dict (the JSON report's fields). `plan`: auto, cells, cover (the static cover, the art "
      "gallery problem) or fewest, as for `guardspeed solve --plan`. `time_limit`: seconds, then TimeoutError; "
      "`threads`: worker threads (default: one per core, at most 8). The GIL is released while solving, and "
      "Ctrl-C stops the run within a tenth of a second.");
  m.def(
      "solve_polygon",
      [](const std::vector<std::pair<double, double>>& points, double evader_speed, const std::string& merge,
         std::optional<double> max_speed_ratio, const std::string& partition_rule, bool verify,
         const std::vector<std::vector<std::pair<double, double>>>& holes, const std::string& plan,
         std::optional<double> time_limit, std::optional<int> threads, const std::string& units, const std::string& crs) {
        SolveOptions o;
        try {
          o = options_from(evader_speed, merge, max_speed_ratio, partition_rule, verify, plan, time_limit);
          if (threads) o.threads = *threads;
          o.units = units;
          o.crs = crs;
          check_options(o);
        } catch (const Error& e) {
          throw py::value_error(one_line(e.what()));
        }
        // Copied into plain data here (the GIL held); validated and solved on the worker.
        RawPolygon raw;
        raw.source = "<points>";
        bool finite = true;
        for (const auto& [x, y] : points) {
          finite = finite && std::isfinite(x) && std::isfinite(y);
          if (finite) raw.ring.emplace_back(Rational(x), Rational(y));
        }
        if (!finite) throw py::value_error("<points>: a coordinate is not a finite number");
        for (const auto& hole : holes) {
          raw.holes.emplace_back();
          for (const auto& [x, y] : hole) {
            if (!std::isfinite(x) || !std::isfinite(y))
              throw py::value_error("<points>: a hole coordinate is not a finite number");
            raw.holes.back().emplace_back(Rational(x), Rational(y));
          }
        }
        return guarded(o, [raw = std::move(raw), o]() mutable {
          return report_to_json(solve_polygon(validate_polygon(std::move(raw)), o));
        });
      },
      py::arg("points"), py::arg("evader_speed") = 1.0, py::arg("merge") = "optimal",
      py::arg("max_speed_ratio") = py::none(), py::arg("partition_rule") = "hybrid", py::arg("verify") = true,
      py::arg("holes") = std::vector<std::vector<std::pair<double, double>>>{}, py::arg("plan") = "auto",
      py::arg("time_limit") = py::none(), py::arg("threads") = py::none(), py::arg("units") = "", py::arg("crs") = "",
      "Plans and proves the polygon with vertices `points` ([(x, y), ...], either orientation, each double "
      "taken exactly) and holes `holes` ([[(x, y), ...], ...]); returns the report as a dict. `time_limit`, "
      "`threads`: as for solve.");
}
