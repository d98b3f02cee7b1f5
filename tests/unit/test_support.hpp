#pragma once
// Helpers the unit tests share: a scratch folder per test run, and the installed apps run as
// separate processes (a crash or a signal then shows as an exit status, not as the test dying).
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sph::test {

/// A fresh, empty path under the temporary folder, unique to this test process.
inline std::filesystem::path scratch(const std::string& prefix, const std::string& name) {
  static const auto stamp = std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  auto p = std::filesystem::temp_directory_path() / ("sph_" + prefix + "_" + stamp) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p.parent_path());
  return p;
}

/// Starts `app` with `args` on one thread; its stdout goes nowhere, its stderr to `stderr_file`
/// (or nowhere when empty).
inline pid_t spawn_app(const std::string& app, const std::vector<std::string>& args,
                       const std::string& stderr_file = "") {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!std::freopen("/dev/null", "w", stdout)) _exit(126);
    if (!std::freopen(stderr_file.empty() ? "/dev/null" : stderr_file.c_str(), "w", stderr)) _exit(126);
    setenv("OMP_NUM_THREADS", "1", 1);
    std::vector<std::string> all{app};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(app.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

/// The exit code of a process, or 128 + the signal that ended it.
inline int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

struct AppResult {
  int rc = 0;
  std::string err;  ///< everything the app wrote to stderr
};

/// Runs `app` to its end and returns its exit code and its stderr.
inline AppResult run_app(const std::string& app, const std::vector<std::string>& args) {
  static int counter = 0;
  const auto err_file = scratch("app_stderr", std::to_string(++counter) + ".txt");
  AppResult r;
  r.rc = wait_for(spawn_app(app, args, err_file.string()));
  std::ifstream in(err_file);
  std::stringstream s;
  s << in.rdbuf();
  r.err = s.str();
  return r;
}

inline std::string file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace sph::test
