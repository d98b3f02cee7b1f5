#include "framework/resources.hpp"

#include <cstdlib>
#include <system_error>

namespace sph::app {

namespace {

Resources locate() {
  namespace fs = std::filesystem;
  std::error_code ec;
  // A program that does not live in PREFIX/bin (the Python module runs in the interpreter's
  // process) names its PREFIX/share/sph in SPH_SHARE_DIR.
  if (const char* dir = std::getenv("SPH_SHARE_DIR"); dir && *dir) {
    const fs::path share(dir);
    if (fs::exists(share / "scripts" / "sph_data.py", ec)) return {share / "scripts", share / "data"};
  }
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (!ec) {
    const fs::path share = exe.parent_path().parent_path() / "share" / "sph";
    if (fs::exists(share / "scripts" / "sph_data.py", ec)) return {share / "scripts", share / "data"};
  }
  const fs::path source(SPH_SOURCE_DIR);
  return {source / "apps" / "scripts", source / "data"};
}

}  // namespace

const Resources& resources() {
  static const Resources r = locate();
  return r;
}

}  // namespace sph::app
