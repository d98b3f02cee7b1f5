#include "framework/command_line.hpp"

#include <iostream>

namespace sph::app {

CommandLine::CommandLine(std::string name, std::string description)
    : app_(std::move(description), std::move(name)) {
  app_.add_option("case", case_text_, "TOML case file (every key is optional; see the list below)")
      ->type_name("CASE.toml");
  out_option_ = app_.add_option("--out", out_text_, "Output directory")->type_name("DIR");
  app_.add_flag("--overwrite", options.overwrite, "Replace the contents of an existing output directory");
  app_.add_option("--restart", restart_text_, "Continue the run stored in DIR")->type_name("DIR");
  app_.add_option("--threads", options.threads, "OpenMP threads (0 = OpenMP default)")
      ->type_name("N")
      ->check(CLI::Range(0, 1 << 16));
  // One value per --set, so that `--set dx=0.01 case.toml` keeps case.toml as the case file.
  app_.add_option("--set", options.sets, "Override one case key (repeatable, applied in order)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

std::optional<int> CommandLine::parse(int argc, char** argv, ParameterSet& params) {
  // The app chose options.out_dir after construction; show it in --help and keep it unless --out.
  out_text_ = options.out_dir.string();
  out_option_->default_str(out_text_);
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app_.help() << "\nCase keys (TOML file or --set key=value):\n" << params.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app_.help("", CLI::AppFormatMode::All) << "\nCase keys (TOML file or --set key=value):\n"
              << params.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app_.exit(e);  // e.g. CLI::Success
    std::cerr << "error: " << e.what() << "\n(run with --help for the usage and the case keys)\n";
    return 2;
  }

  options.out_dir = out_text_;
  options.case_file.reset();
  if (!case_text_.empty()) options.case_file = case_text_;
  options.restart.reset();
  if (!restart_text_.empty()) options.restart = restart_text_;

  try {
    if (options.case_file) params.load_file(*options.case_file);
    for (const std::string& assignment : options.sets) params.set_override(assignment);
  } catch (const CaseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return std::nullopt;
}

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const CaseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace sph::app
