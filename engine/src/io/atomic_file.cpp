#include "keyscope/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <string>

namespace keyscope::io {

FileWriteError::FileWriteError(std::filesystem::path path, const std::string& message)
    : std::runtime_error("cannot write " + path.string() + ": " + message), path_(std::move(path)) {}

void write_file_atomic(const std::filesystem::path& path, std::string_view bytes) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // mkstemp gives a unique name in the same folder, so rename() stays on one file system.
  std::string temporary_name(".");
  temporary_name.append(path.filename().string());
  temporary_name.append(".tmp-XXXXXX");
  std::string temporary = (folder / temporary_name).string();
  const int descriptor = ::mkstemp(temporary.data());
  if (descriptor < 0) throw FileWriteError(path, std::strerror(errno));
  const auto give_up = [&](int error_number) {
    ::close(descriptor);
    ::unlink(temporary.c_str());
    throw FileWriteError(path, std::strerror(error_number));
  };
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t count = ::write(descriptor, bytes.data() + written, bytes.size() - written);
    if (count < 0) {
      if (errno == EINTR) continue;
      give_up(errno);
    }
    written += static_cast<std::size_t>(count);
  }
  // mkstemp creates 0600: keep the mode of the file being replaced, else the usual 0644.
  std::error_code status;
  const std::filesystem::perms old_mode = std::filesystem::status(path, status).permissions();
  const mode_t mode = (!status && old_mode != std::filesystem::perms::unknown)
                          ? static_cast<mode_t>(old_mode & std::filesystem::perms::all)
                          : mode_t{0644};
  if (::fchmod(descriptor, mode) != 0) give_up(errno);
  if (::fsync(descriptor) != 0) give_up(errno);
  if (::close(descriptor) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    throw FileWriteError(path, std::strerror(error_number));
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    throw FileWriteError(path, std::strerror(error_number));
  }
}

}  // namespace keyscope::io
