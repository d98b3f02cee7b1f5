#pragma once
/// The command line shared by every app: `app [CASE.toml] [--out DIR] [--overwrite] [--restart DIR]
/// [--threads N] [--set key=value]...`. The case keys themselves live in ParameterSet, so
/// `--help` lists them and `--set` reaches every one of them.
#include <sph/collective.hpp>

#include <filesystem>
#include <memory>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "framework/parameters.hpp"

namespace sph::app {

struct RunOptions {
  std::optional<std::filesystem::path> case_file;  ///< positional argument, optional
  std::filesystem::path out_dir;                   ///< --out DIR (the app sets the default before parse)
  bool overwrite = false;                          ///< --overwrite
  std::optional<std::filesystem::path> restart;    ///< --restart DIR (continue the run stored in DIR)
  int threads = 0;                                 ///< --threads N (0 = OpenMP default)
  std::vector<std::string> sets;                   ///< --set key=value, repeatable, in order
  /// The ranks of a run started by mpirun over several processes (docs/parallel.md); null on
  /// one process. Set by run_case from MPI, not from the command line.
  std::shared_ptr<Collective> ranks;
};

class CommandLine {
 public:
  CommandLine(std::string name, std::string description);
  /// Apps add their own extra options (e.g. bench adds --steps) before parse().
  CLI::App& app() { return app_; }
  RunOptions options;
  /// Parses argv, then loads the case file (if given) into params, then applies every --set in
  /// order. Returns std::nullopt when the program should go on; otherwise the exit code to return
  /// at once: 0 after --help (CLI11's usage and params.help() on stdout), 2 after any bad input
  /// (CLI11 parse error or CaseError), having printed "error: <message>" to stderr.
  std::optional<int> parse(int argc, char** argv, ParameterSet& params);

 private:
  CLI::App app_;
  CLI::Option* out_option_ = nullptr;
  // CLI11 2.1 mistakes std::filesystem::path for a container of paths, so the path options
  // are read as text and converted after parsing.
  std::string case_text_;
  std::string out_text_;
  std::string restart_text_;
};

/// Runs body and turns an escaping CaseError into "error: ..." on stderr and exit code 2, any other
/// std::exception into "error: ..." and exit code 1.
int run_guarded(const std::function<int()>& body);

}  // namespace sph::app
