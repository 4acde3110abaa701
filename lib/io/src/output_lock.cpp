#include "dcmstress/io/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include "dcmstress/input_error.hpp"

namespace dcmstress::io {
namespace {

// The pid the holder wrote into the lock file, or "unknown" while it has not yet.
std::string holder_pid(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return "unknown";
  char buffer[32] = {};
  const ssize_t n = ::read(fd, buffer, sizeof buffer - 1);
  ::close(fd);
  std::string pid(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "unknown" : pid;
}

// Whether the open descriptor is still the file at `file` (it may have been
// removed by a holder that ended between our open and our flock).
bool same_file(int fd, const std::filesystem::path& file) {
  struct stat held, named;
  return ::fstat(fd, &held) == 0 && ::stat(file.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
         held.st_ino == named.st_ino;
}

}  // namespace

OutputLock::OutputLock(const std::filesystem::path& folder) : file_(folder / kFileName) {
  std::error_code ec;
  created_ = !std::filesystem::exists(folder, ec);
  std::filesystem::create_directories(folder, ec);
  if (ec) throw InputError("--out " + folder.string() + ": cannot create the folder: " + ec.message());
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw InputError("--out " + folder.string() + ": cannot create the lock file " + file_.string() + ": " +
                       std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd_);
      fd_ = -1;
      if (error == EINTR) continue;
      if (error == EWOULDBLOCK)
        throw InputError("--out " + folder.string() + ": in use by another dcmstress process (pid " +
                         holder_pid(file_) + ", lock " + file_.string() +
                         "); wait until it ends, or use another folder");
      throw InputError("--out " + folder.string() + ": cannot lock " + file_.string() + ": " + std::strerror(error));
    }
    if (!same_file(fd_, file_)) {  // locked a file its holder removed as it ended: try the new one
      ::close(fd_);
      fd_ = -1;
      continue;
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
      const int error = errno;
      release();
      throw InputError("--out " + folder.string() + ": cannot write the lock file " + file_.string() + ": " +
                       std::strerror(error));
    }
    return;
  }
  throw InputError("--out " + folder.string() + ": the lock file " + file_.string() + " keeps changing; try again");
}

OutputLock::~OutputLock() { release(); }

OutputLock::OutputLock(OutputLock&& other) noexcept
    : file_(std::move(other.file_)), fd_(std::exchange(other.fd_, -1)), created_(other.created_) {}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    release();
    file_ = std::move(other.file_);
    fd_ = std::exchange(other.fd_, -1);
    created_ = other.created_;
  }
  return *this;
}

void OutputLock::release() noexcept {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());  // while still locked, so no other process holds this file
  ::close(fd_);
  fd_ = -1;
  if (created_) ::rmdir(file_.parent_path().c_str());  // a folder made for nothing goes again (only if empty)
}

}  // namespace dcmstress::io
