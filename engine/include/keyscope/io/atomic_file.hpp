#pragma once
// Writing a file so that an interrupted write leaves the old file or none, never half a file:
// the bytes go to a temporary file in the same folder, are flushed to disk, and the temporary
// is renamed over the target (rename is atomic within one file system).

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace keyscope::io {

class FileWriteError : public std::runtime_error {
 public:
  FileWriteError(std::filesystem::path path, const std::string& message);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Replaces (or creates) `path` with exactly `bytes`. Throws FileWriteError naming the path and
// the system's reason (missing folder, no permission, disk full...); the old file, if any, is
// then untouched and no temporary is left behind.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

}  // namespace keyscope::io
