// sph.run: the apps' case runner (apps/framework/runner.hpp) from Python, with the same keys,
// defaults, checks and messages as the command line: the keys go in as `--set key=value` would.
#include "module.hpp"

#include "cases/dam_break_3d_case.hpp"
#include "cases/dam_break_case.hpp"
#include "cases/dam_break_obstacle_case.hpp"
#include "cases/still_water_case.hpp"
#include "cases/water_entry_case.hpp"
#include "framework/runner.hpp"

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <sph/collective.hpp>

#include <omp.h>

#include <cstdlib>
#include <iostream>
#include <memory>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <variant>

namespace sph::python {

namespace {

using Definition = std::variant<app::CaseDefinition<2>, app::CaseDefinition<3>>;

/// The shipped cases, by the names of their apps.
const std::map<std::string, std::function<Definition()>>& case_table() {
  static const std::map<std::string, std::function<Definition()>> table{
      {"dam_break", [] { return Definition(app::dam_break_case()); }},
      {"dam_break_obstacle", [] { return Definition(app::dam_break_obstacle_case()); }},
      {"dam_break_3d", [] { return Definition(app::dam_break_3d_case()); }},
      {"still_water", [] { return Definition(app::still_water_case()); }},
      {"water_entry", [] { return Definition(app::water_entry_case()); }},
  };
  return table;
}

Definition definition(const std::string& name) {
  const auto& t = case_table();
  const auto it = t.find(name);
  if (it == t.end()) {
    std::string known;
    for (const auto& [k, f] : t) known += (known.empty() ? "" : ", ") + k;
    throw app::CaseError("unknown case '" + name + "' (the cases: " + known + ")");
  }
  return it->second();
}

py::object value_object(const app::ParamValue& v) {
  return std::visit(
      [](const auto& x) -> py::object {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::vector<app::Probe>>) {
          py::list out;
          for (const auto& p : x) {
            py::dict d;
            d["name"] = p.name;
            d["at"] = p.at;
            if (!p.normal.empty()) d["normal"] = p.normal;
            if (p.size > 0) d["size"] = p.size;
            out.append(d);
          }
          return out;
        } else {
          return py::cast(x);
        }
      },
      v);
}

const char* type_name(app::ParamType t) {
  switch (t) {
    case app::ParamType::real: return "real";
    case app::ParamType::integer: return "integer";
    case app::ParamType::boolean: return "boolean";
    case app::ParamType::string: return "string";
    case app::ParamType::choice: return "choice";
    case app::ParamType::vector: return "vector";
    case app::ParamType::probes: return "probes";
  }
  return "?";
}

template <int D>
app::ParameterSet parameters(const app::CaseDefinition<D>& def, const std::optional<std::string>& case_file,
                             const std::vector<std::string>& sets) {
  app::ParameterSet params = app::case_parameters(def);
  if (case_file) params.load_file(*case_file);
  for (const auto& s : sets) params.set_override(s);
  return params;
}

/// The keys of a case: one dict per key (key, type, default, unit, description, min, max, choices).
py::list case_keys(const std::string& name) {
  return std::visit(
      [](const auto& def) {
        py::list out;
        const app::ParameterSet params = app::case_parameters(def);
        for (const auto& s : params.specs()) {
          py::dict d;
          d["key"] = s.key;
          d["type"] = type_name(s.type);
          d["default"] = value_object(s.default_value);
          d["unit"] = s.unit;
          d["description"] = s.description;
          if (s.type == app::ParamType::real || s.type == app::ParamType::integer || s.type == app::ParamType::vector) {
            d["min"] = s.min;
            d["max"] = s.max;
          }
          if (s.type == app::ParamType::choice) d["choices"] = s.choices;
          out.append(d);
        }
        return out;
      },
      definition(name));
}

std::string case_help(const std::string& name) {
  return std::visit([](const auto& def) { return def.description + "\n\n" + app::case_parameters(def).help(); },
                    definition(name));
}

/// The effective keys (every key with its value) after a case file and the assignments, as the
/// run would take them (derived defaults included); raises CaseError as the run would.
py::dict case_values(const std::string& name, std::optional<std::string> case_file, const std::vector<std::string>& sets) {
  return std::visit(
      [&](const auto& def) {
        app::ParameterSet params = parameters(def, case_file, sets);
        const app::ParameterSet given = params;
        try {
          if (def.derive) def.derive(params);
        } catch (const app::CaseError& e) {
          throw app::CaseError(given.with_origins(e.what()));
        }
        py::dict d;
        for (const auto& s : params.specs()) {
          app::ParamValue v;
          switch (s.type) {
            case app::ParamType::real: v = params.real(s.key); break;
            case app::ParamType::integer: v = params.integer(s.key); break;
            case app::ParamType::boolean: v = params.boolean(s.key); break;
            case app::ParamType::string:
            case app::ParamType::choice: v = params.string(s.key); break;
            case app::ParamType::vector: v = params.vector(s.key); break;
            case app::ParamType::probes: v = params.probes(s.key); break;
          }
          d[py::str(s.key)] = value_object(v);
        }
        return d;
      },
      definition(name));
}

/// The ranks mpirun (or srun) started this interpreter on, if it did (docs/parallel.md): MPI is
/// started only where the launcher's environment names a job of several ranks, so a plain
/// `python3` never starts it (nor the daemon a singleton MPI start spawns).
std::shared_ptr<Collective> launched() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!size) size = std::getenv("PMI_SIZE");
  const bool launched = (size && std::atoi(size) > 1) || std::getenv("PMIX_RANK");
  return launched ? launched_ranks() : nullptr;
}

}  // namespace

std::shared_ptr<Collective> interpreter_ranks() {
  static const std::shared_ptr<Collective> ranks = launched();
  return ranks;
}

namespace {

/// Runs a case as its app would; returns {"code", "dir", "failure"}. CaseError for bad input.
/// Started by mpirun over several ranks, over all of them (every rank calls it alike; rank 0
/// writes and speaks, and each returns once rank 0 has written everything).
py::dict run_case(const std::string& name, std::optional<std::string> case_file, std::optional<std::string> out,
                  bool overwrite, std::optional<std::string> restart, int threads, const std::vector<std::string>& sets,
                  std::optional<py::function> progress) {
  if (threads < 0) throw app::CaseError("threads = " + std::to_string(threads) + ": expected 0 (the OpenMP default) or more");
  Definition def = definition(name);
  app::RunOptions opt;
  if (case_file) opt.case_file = *case_file;
  opt.out_dir = out ? std::filesystem::path(*out) : std::filesystem::path("out") / name;
  opt.overwrite = overwrite;
  if (restart) opt.restart = *restart;
  opt.threads = threads;
  opt.sets = sets;
  opt.ranks = interpreter_ranks();
  const bool quiet = opt.ranks && opt.ranks->rank() != 0;

  SignalPoll poll;
  app::RunControl control;
  control.stop = [&poll] { return poll.interrupted(); };
  if (progress) {
    control.progress = [&poll, &progress](const app::RunProgress& p) {
      py::gil_scoped_acquire gil;
      if (poll.has_error()) return;
      try {
        py::dict d;
        d["time"] = p.time;
        d["end_time"] = p.end_time;
        d["step"] = p.step;
        d["dt"] = p.dt;
        d["steps_per_second"] = p.steps_per_second;
        d["particles"] = p.particles;
        d["eta_seconds"] = p.eta_seconds;
        (*progress)(d);
      } catch (py::error_already_set& e) {
        poll.keep(e);
      }
    };
  }
  const int threads_before = omp_get_max_threads();
  int code = 0;
  std::visit(
      [&](const auto& d) {
        // Bad input raises here, with the GIL held, before the run touches any file.
        app::ParameterSet params = parameters(d, opt.case_file ? std::optional<std::string>(opt.case_file->string())
                                                               : std::nullopt,
                                              opt.sets);
        std::exception_ptr failure;
        {
          py::gil_scoped_release release;
          std::streambuf* const kept = std::cerr.rdbuf();
          if (quiet) std::cerr.rdbuf(nullptr);
          try {
            code = app::run_case(d, std::move(params), opt, &control);
            // Every rank returns once rank 0 has written the run's files (a Result reads them).
            if (opt.ranks) opt.ranks->broadcast(std::string(), 0);
          } catch (...) {
            failure = std::current_exception();
          }
          std::cerr.rdbuf(kept);
        }
        omp_set_num_threads(threads_before);
        if (failure) std::rethrow_exception(failure);
      },
      def);
  poll.rethrow();
  py::dict r;
  r["code"] = code;
  r["dir"] = control.dir.string();
  r["failure"] = control.failure;
  return r;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("case_names", [] {
    std::vector<std::string> names;
    for (const auto& [k, f] : case_table()) names.push_back(k);
    return names;
  });
  m.def("case_dimension", [](const std::string& name) { return definition(name).index() == 0 ? 2 : 3; });
  m.def("case_keys", &case_keys, py::arg("case"));
  m.def("case_help", &case_help, py::arg("case"));
  m.def("case_values", &case_values, py::arg("case"), py::arg("case_file") = py::none(),
        py::arg("sets") = std::vector<std::string>{});
  m.def("ranks", [] {
    const auto r = interpreter_ranks();
    return r ? py::make_tuple(r->rank(), r->size()) : py::make_tuple(0, 1);
  });
  m.def("run_case", &run_case, py::arg("case"), py::arg("case_file"), py::arg("out"), py::arg("overwrite"),
        py::arg("restart"), py::arg("threads"), py::arg("sets"), py::arg("progress"));
}

}  // namespace sph::python
