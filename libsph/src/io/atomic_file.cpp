#include <sph/io/atomic_file.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace sph::io {

namespace fs = std::filesystem;

namespace {

// rename() alone is atomic against a killed process; fsync of the data and then of the directory
// entry also makes it atomic against a power cut, which matters for checkpoints.
void sync_path(const fs::path& path, bool required) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (required) throw std::system_error(errno, std::generic_category(), "open " + path.string());
    return;
  }
  const int rc = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  // Some file systems refuse fsync on a directory; the data itself is already safe then.
  if (rc != 0 && required)
    throw std::system_error(saved, std::generic_category(), "fsync " + path.string());
}

}  // namespace

fs::path temporary_path(const fs::path& target) {
  // Appending (rather than "." + name) sidesteps a GCC 12 -Wrestrict false positive.
  std::string name(".");
  name += target.filename().string();
  name += ".tmp";
  return target.parent_path() / name;
}

void write_atomically(const fs::path& target,
                      const std::function<void(const fs::path& temporary)>& writer) {
  if (target.filename().empty())
    throw std::invalid_argument("write_atomically: target has no file name: " + target.string());
  const fs::path temporary = temporary_path(target);
  try {
    writer(temporary);
    sync_path(temporary, true);
    fs::rename(temporary, target);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  const fs::path dir = target.parent_path();
  sync_path(dir.empty() ? fs::path(".") : dir, false);
}

void write_text_atomically(const fs::path& target, const std::string& text) {
  write_atomically(target, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error("cannot create " + temporary.string() + ": " + std::strerror(errno));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write " + temporary.string() + ": " + std::strerror(errno));
  });
}

}  // namespace sph::io
