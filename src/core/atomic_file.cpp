#include "core/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"

namespace wm {
namespace {

[[noreturn]] void fail(const std::string& path, int error, bool existed) {
  throw WireMeshError(ErrorKind::Io, path + ": cannot be written (" + std::strerror(error) + "); " +
                                         (existed ? "the previous file is unchanged" : "nothing was written"));
}

bool writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

std::string temporaryName(const std::string& path) {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  const std::filesystem::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + ".wm-" + std::to_string(rng() % 1000000000ull))).string();
}

}  // namespace

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : std::string(".");
  struct stat old {};
  const bool existed = ::stat(path.c_str(), &old) == 0;
  if (existed && S_ISDIR(old.st_mode)) fail(path, EISDIR, false);
  const mode_t mode = existed ? (old.st_mode & 07777) : 0666;  // a new file: 0666 less the umask

  // An unnamed file first; a hidden temporary name where the file system has none.
  std::string temp;
  int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, mode);
  if (fd < 0) {
    if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) fail(path, errno, existed);
    temp = temporaryName(path);
    fd = ::open(temp.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, mode);
    if (fd < 0) fail(path, errno, existed);
  }
  auto abandon = [&](int error) {
    ::close(fd);
    if (!temp.empty()) ::unlink(temp.c_str());
    fail(path, error, existed);
  };
  if (existed) (void)::fchmod(fd, mode);  // keep the old file's permissions
  if (!writeAll(fd, bytes) || ::fsync(fd) != 0) abandon(errno);
  if (temp.empty()) {
    // Name the unnamed file, then rename it over the target.
    temp = temporaryName(path);
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, temp.c_str(), AT_SYMLINK_FOLLOW) != 0) {
      const int error = errno;
      temp.clear();
      abandon(error);
    }
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail(path, error, existed);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail(path, error, existed);
  }
  // The rename itself reaches the disk with the directory.
  if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace wm
