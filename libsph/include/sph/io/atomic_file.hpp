#pragma once
/// Replace a file so that readers (and a restart after a crash) see either the old or the new
/// contents, never a half-written file.
#include <filesystem>
#include <functional>
#include <string>

namespace sph::io {

/// Path of the temporary `write_atomically` hands to its writer: `.name.tmp` next to `target`,
/// so the final rename stays within one file system.
std::filesystem::path temporary_path(const std::filesystem::path& target);

/// Calls `writer(temporary)`, flushes the temporary to disk, then renames it onto `target`.
/// If the writer (or the flush or rename) throws, the temporary is removed, `target` is left as it
/// was, and the exception propagates.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& temporary)>& writer);

/// `write_atomically` for a text file; throws std::runtime_error if the text cannot be written.
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

}  // namespace sph::io
