// formation._formation: the C++ library as a Python extension (pybind11). Thin on purpose: every
// call maps onto a library function the CLI also calls (scenario.h, simulation.h,
// analyze_request.h, design_request.h, plot.h, sweep.h, the CLI's own commands), so the numbers and
// the error messages are the CLI's. The Python package (python/formation/__init__.py) adds
// numpy/pandas views, the keyword-argument front ends and the Dask path of sweeps.
//
// JSON crosses the boundary as text (nlohmann::json::dump, Python's json.loads): doubles are
// written shortest-round-trip, so no number changes on the way. Every long C++ call releases the
// GIL, so Python threads fly in parallel.
#include <mujoco/mujoco.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/analysis_report.h"
#include "analysis/analyze_request.h"
#include "base/errors.h"
#include "base/output_paths.h"
#include "cli/commands.h"
#include "cli/flight_flags.h"
#include "design/design_report.h"
#include "design/design_request.h"
#include "fleet/model.h"
#include "flight/scenario.h"
#include "flight/simulation.h"
#include "flight/telemetry.h"
#include "plot.h"
#include "reports/run_report.h"
#include "sweep/sweep.h"

namespace py = pybind11;

namespace formation {
namespace {

py::object ToPython(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

struct PyRunResult {
  nlohmann::json summary;
  Telemetry telemetry;
};

// The CSV's columns (telemetry.h): t, tau, then N_x .. N_thrust_rate per drone, then under
// packets N_aoi, N_lost per drone, with a schedule or reserves N_status per drone, then
// min_clearance.
std::vector<std::string> TelemetryColumns(const Telemetry& telemetry) {
  std::vector<std::string> columns = {"t", "tau"};
  for (const std::string& name : telemetry.drone_names) {
    for (const char* column : kDroneTelemetryColumns) columns.push_back(name + "_" + column);
  }
  for (size_t i = 0; telemetry.packets && i < telemetry.drone_names.size(); ++i) {
    for (const char* column : kDroneNetworkColumns) {
      columns.push_back(telemetry.drone_names[i] + "_" + column);
    }
  }
  for (size_t i = 0; telemetry.statuses && i < telemetry.drone_names.size(); ++i) {
    columns.push_back(telemetry.drone_names[i] + "_" + kStatusColumn);
  }
  columns.push_back(kClearanceColumn);
  return columns;
}

py::array_t<double> TelemetryArray(const Telemetry& telemetry) {
  const size_t n = telemetry.drone_names.size();
  const size_t per_drone = kDroneTelemetryColumns.size();
  const size_t network = telemetry.packets ? kDroneNetworkColumns.size() * n : 0;
  const size_t statuses = telemetry.statuses ? n : 0;
  const size_t width = 2 + per_drone * n + network + statuses + 1;
  py::array_t<double> out({telemetry.samples.size(), width});
  auto a = out.mutable_unchecked<2>();
  for (size_t r = 0; r < telemetry.samples.size(); ++r) {
    const TelemetrySample& s = telemetry.samples[r];
    a(r, 0) = s.t;
    a(r, 1) = s.tau;
    for (size_t i = 0; i < n; ++i) {
      const DroneSample& d = s.drones[i];
      const double values[] = {d.x, d.y, d.theta, d.v, d.omega, d.thrust, d.torque, d.thrust_rate};
      for (size_t c = 0; c < per_drone; ++c) a(r, 2 + per_drone * i + c) = values[c];
    }
    for (size_t i = 0; network > 0 && i < n; ++i) {
      a(r, 2 + per_drone * n + 2 * i) = s.network[i].aoi;
      a(r, 3 + per_drone * n + 2 * i) = static_cast<double>(s.network[i].lost);
    }
    for (size_t i = 0; i < statuses; ++i) {
      a(r, 2 + per_drone * n + network + i) = static_cast<double>(s.status[i]);
    }
    a(r, width - 1) = s.min_clearance;
  }
  return out;
}

// The fleet is shared by the Python object and the flights running on other threads.
PyRunResult SimulateFleet(const std::shared_ptr<Fleet>& fleet, const Scenario& scenario,
                          double duration, double telemetry_rate) {
  PyRunResult out;
  py::gil_scoped_release release;
  const SimulationOptions options = ScenarioOptions(scenario, duration, telemetry_rate);
  RunResult result = Simulate(*fleet, options);
  out.summary = SummaryJson(*fleet, options, result);
  out.telemetry = std::move(result.telemetry);
  return out;
}

py::dict FleetNeighbours(const Fleet& fleet) {
  py::dict out;
  for (int i = 0; i < fleet.size(); ++i) {
    py::list heard;
    for (int j : fleet.topology.neighbours[i]) heard.append(fleet.drones[j].name);
    out[py::str(fleet.drones[i].name)] = heard;
  }
  return out;
}

// argv as the CLI gets it; CLI11's parse errors are bad input (exit 2) too.
int RunCli(const std::vector<std::string>& args) {
  py::gil_scoped_release release;
  CLI::App app{"formation"};
  app.require_subcommand(1);
  cli::Commands commands = cli::AddCommands(app);
  std::vector<std::string> argv_text = {"formation"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<const char*> argv;
  for (const std::string& arg : argv_text) argv.push_back(arg.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& error) {
    throw InputError(std::string(error.what()) + " (see --help)");
  }
  const int status = commands.Run();
  std::fflush(stdout);
  return status;
}

// `fleet` None: the scenario's model is loaded (a shipped name found as --model finds it).
py::object PyAnalyze(const Scenario& scenario, const std::shared_ptr<Fleet>& fleet,
                     std::optional<double> d, const std::string& system,
                     std::optional<std::string> bounds) {
  AnalyzeRequest request;
  request.scenario = scenario;
  request.d = d;
  request.system = system;
  request.bounds = bounds;
  nlohmann::json json;
  {
    py::gil_scoped_release release;
    AnalyzeOutcome out;
    if (request.system.empty() && fleet) {
      out = RunAnalyze(request, *fleet);
    } else {
      if (request.system.empty()) {
        if (request.bounds) ParseBounds(*request.bounds);  // a bad name before any work
        request.scenario.model = cli::ResolveModelPath(request.scenario.model);
      }
      out = RunAnalyze(request);
    }
    json = ToJson(out.report, out.subject);
    if (!out.note.empty() && !json.contains("note")) json["note"] = out.note;
  }
  return ToPython(json);
}

py::object PyDesign(DesignRequest request) {
  nlohmann::json json;
  {
    py::gil_scoped_release release;
    std::function<void(const std::string&)> progress;
    if (request.verbose) {
      progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    }
    request.model = cli::ResolveModelPath(request.model);
    const DesignOutcome outcome = RunDesign(request, progress);
    json = ToJson(outcome.result, outcome.options, outcome.subject);
    json["designed"] = outcome.designed;
  }
  return ToPython(json);
}

std::vector<std::string> PyPlot(const std::string& telemetry, const std::string& summary,
                                const std::string& out_dir) {
  py::gil_scoped_release release;
  CheckOutputFolder(out_dir, "--out-dir");
  return WriteFigures(LoadFigureInputs(telemetry, summary), out_dir);
}

py::object RunSweepLocal(const std::string& cases_json, int threads, SweepJournal* journal,
                         py::object progress) {
  const nlohmann::json cases = nlohmann::json::parse(cases_json);
  const std::vector<nlohmann::json> list(cases.begin(), cases.end());
  SweepRunOptions options;
  options.threads = threads;
  options.journal = journal;
  if (!progress.is_none()) {
    // Called on the pool's threads, under RunSweep's lock: take the GIL for Python's callback.
    options.progress = [progress](const nlohmann::json& row, int done, int total) {
      py::gil_scoped_acquire acquire;
      const py::object keep_going = progress(ToPython(row), done, total);
      return keep_going.is_none() || keep_going.cast<bool>();
    };
  }
  SweepRunResult result;
  {
    py::gil_scoped_release release;
    result = RunSweep(list, options);
  }
  py::dict out;
  out["rows"] = ToPython(nlohmann::json(result.rows));
  out["flown"] = result.flown;
  out["from_journal"] = result.from_journal;
  out["stopped"] = result.stopped;
  return out;
}

}  // namespace
}  // namespace formation

PYBIND11_MODULE(_formation, m) {
  using namespace formation;
  m.doc() = "The formation C++ library (internal; use the formation package).";
  // As the CLI: a MuJoCo warning ends its flight (simulation.h); say it on stderr, not in
  // MUJOCO_LOG.TXT of the working folder.
  mju_user_warning = [](const char* message) {
    std::fprintf(stderr, "formation: MuJoCo warning: %s\n", message);
  };
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "Bad input (a file, field, flag or keyword): what the CLI reports with exit status 2. The "
      "message is the CLI's, naming the flag (e.g. '--gains: ...').";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& error) {
      input_error(error.what());
    }
  });

  py::class_<Fleet, std::shared_ptr<Fleet>>(m, "Fleet", "A loaded fleet file (models/README.md).")
      .def_property_readonly(
          "source", [](const Fleet& f) { return f.source; }, "The file it was loaded from.")
      .def_property_readonly(
          "name", [](const Fleet& f) { return f.name; }, "<mujoco model=...>.")
      .def_property_readonly(
          "drones",
          [](const Fleet& f) {
            std::vector<std::string> names;
            for (const Drone& d : f.drones) names.push_back(d.name);
            return names;
          },
          "Drone names (formation/drones), drone 1..n.")
      .def_property_readonly(
          "masses",
          [](const Fleet& f) {
            std::vector<double> v;
            for (const Drone& d : f.drones) v.push_back(d.mass);
            return v;
          },
          "m_i [kg] per drone, from the compiled model.")
      .def_property_readonly(
          "yaw_inertias",
          [](const Fleet& f) {
            std::vector<double> v;
            for (const Drone& d : f.drones) v.push_back(d.yaw_inertia);
            return v;
          },
          "J_i [kg m^2] per drone, from the compiled model.")
      .def_property_readonly("neighbours", &FleetNeighbours,
                             "formation/neighbours: {drone: [drones it hears]} (its N_i).")
      .def_property_readonly(
          "informed",
          [](const Fleet& f) {
            std::vector<std::string> names;
            for (int i = 0; i < f.size(); ++i) {
              if (f.topology.informed[i]) names.push_back(f.drones[i].name);
            }
            return names;
          },
          "formation/informed: the drones that know xi*.")
      .def_property_readonly(
          "offsets",
          [](const Fleet& f) {
            py::array_t<double> a({static_cast<size_t>(f.size()), size_t{2}});
            auto v = a.mutable_unchecked<2>();
            for (int i = 0; i < f.size(); ++i) {
              v(i, 0) = f.offsets[i].x();
              v(i, 1) = f.offsets[i].y();
            }
            return a;
          },
          "formation/offsets: Delta_i [m], world frame, an n x 2 array in drone order.")
      .def_property_readonly(
          "target_velocity",
          [](const Fleet& f) {
            return std::vector<double>{f.target_velocity.x(), f.target_velocity.y()};
          },
          "xi* [m/s], world frame (formation/target_speed at formation/target_heading).")
      .def_property_readonly(
          "gains", [](const Fleet& f) { return f.gains.AsArray(); },
          "formation/gains: (k1, k2, k3, k4).")
      .def_property_readonly(
          "delay", [](const Fleet& f) { return f.delay.spec(); }, "formation/delay: the delay law.")
      .def_property_readonly(
          "delay_rate_bound", [](const Fleet& f) { return f.delay_rate_bound; },
          "formation/delay_rate_bound: d of Theorem 1.")
      .def_property_readonly(
          "sideslip_damping", [](const Fleet& f) { return f.sideslip_damping; },
          "formation/sideslip_damping: c [N s/m].")
      .def_property_readonly(
          "min_speed", [](const Fleet& f) { return f.min_speed; }, "formation/min_speed [m/s].")
      .def_property_readonly(
          "divergence_error", [](const Fleet& f) { return f.divergence_error; },
          "formation/divergence_error [m].")
      .def_property_readonly(
          "divergence_velocity_error", [](const Fleet& f) { return f.divergence_velocity_error; },
          "formation/divergence_velocity_error [m/s].")
      .def("__len__", &Fleet::size)
      .def("__repr__", [](const Fleet& f) {
        return "<formation.Fleet '" + f.name + "' from " + f.source + ": " +
               std::to_string(f.size()) + " drones>";
      });

  m.def(
      "_load_fleet",
      [](const std::string& path) {
        py::gil_scoped_release release;
        return std::make_shared<Fleet>(LoadFleet(cli::ResolveModelPath(path)));
      },
      py::arg("path"));
  m.def(
      "_resolve_model_path", [](const std::string& path) { return cli::ResolveModelPath(path); },
      py::arg("path"));

  py::class_<PyRunResult>(m, "_RunResult")
      .def_property_readonly("summary", [](const PyRunResult& r) { return ToPython(r.summary); })
      .def_property_readonly("drone_names",
                             [](const PyRunResult& r) { return r.telemetry.drone_names; })
      .def_property_readonly("columns",
                             [](const PyRunResult& r) { return TelemetryColumns(r.telemetry); })
      .def("array", [](const PyRunResult& r) { return TelemetryArray(r.telemetry); });
  py::class_<Scenario>(m, "_Scenario", "A flight's scenario (src/scenario.h), as text.")
      .def(py::init<>())
      .def_readwrite("model", &Scenario::model)
      .def_readwrite("gains", &Scenario::gains)
      .def_readwrite("delay", &Scenario::delay)
      .def_readwrite("broadcast_rate", &Scenario::broadcast_rate_hz)
      .def_readwrite("loss", &Scenario::loss)
      .def_readwrite("jitter", &Scenario::jitter)
      .def_readwrite("links", &Scenario::links)
      .def_readwrite("safety_filter", &Scenario::safety_filter)
      .def_readwrite("events", &Scenario::events);
  m.def("_simulate", &SimulateFleet, py::arg("fleet"), py::arg("scenario"), py::arg("duration"),
        py::arg("telemetry_rate"));
  m.def("_analyze", &PyAnalyze, py::arg("scenario"), py::arg("fleet"), py::arg("d"),
        py::arg("system"), py::arg("bounds"));

  py::class_<DesignRequest>(m, "_DesignRequest")
      .def(py::init<>())
      .def_readwrite("model", &DesignRequest::model)
      .def_readwrite("d", &DesignRequest::d)
      .def_readwrite("min_decay", &DesignRequest::min_decay)
      .def_readwrite("gain_bounds", &DesignRequest::gain_bounds)
      .def_readwrite("starts", &DesignRequest::starts)
      .def_readwrite("seed", &DesignRequest::seed)
      .def_readwrite("start_gains", &DesignRequest::start_gains)
      .def_readwrite("max_iterations", &DesignRequest::max_iterations)
      .def_readwrite("time_limit", &DesignRequest::time_limit)
      .def_readwrite("bound", &DesignRequest::bound)
      .def_readwrite("limited_memory", &DesignRequest::limited_memory)
      .def_readwrite("verbose", &DesignRequest::verbose)
      .def_readwrite("write_model", &DesignRequest::write_model);
  m.def("_design", &PyDesign, py::arg("request"));
  m.def("_plot", &PyPlot, py::arg("telemetry"), py::arg("summary"), py::arg("out_dir"));
  m.def("_cli", &RunCli, py::arg("args"),
        "Runs `formation ARGS...` in this process (the CLI's flags and checks); its exit status.");

  // Sweeps (sweep.h).
  m.def(
      "_expand_sweep",
      [](const std::string& sweep_json, const std::string& what) {
        std::vector<nlohmann::json> cases;
        {
          py::gil_scoped_release release;
          cases = ExpandSweep(nlohmann::json::parse(sweep_json), what);
        }
        return nlohmann::json(cases).dump();
      },
      py::arg("sweep_json"), py::arg("what"));
  m.def(
      "_run_sweep_case",
      [](const std::string& case_json) {
        const nlohmann::json c = nlohmann::json::parse(case_json);
        nlohmann::json row;
        {
          py::gil_scoped_release release;
          row = RunSweepCase(c);
        }
        return row.dump();
      },
      py::arg("case_json"));
  m.def("_sweep_flights_flown", &SweepFlightsFlown);
  m.def("_sweep_columns", &SweepColumns, py::arg("bounds"));
  py::class_<SweepJournal>(m, "_SweepJournal")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def_property_readonly("path", &SweepJournal::path)
      .def("contains", &SweepJournal::Contains, py::arg("id"))
      .def("rows_json",
           [](const SweepJournal& j) {
             nlohmann::json rows = nlohmann::json::object();
             for (const auto& [id, row] : j.rows()) rows[id] = row;
             return rows.dump();
           })
      .def(
          "append_json",
          [](SweepJournal& j, const std::string& row) { j.Append(nlohmann::json::parse(row)); },
          py::arg("row_json"));
  m.def("_run_sweep", &RunSweepLocal, py::arg("cases_json"), py::arg("threads"), py::arg("journal"),
        py::arg("progress"));
}
