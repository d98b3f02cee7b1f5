#include "framework/resources.hpp"

#include <system_error>

namespace sph::app {

namespace {

Resources locate() {
  namespace fs = std::filesystem;
  std::error_code ec;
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
