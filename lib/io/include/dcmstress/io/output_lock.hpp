#pragma once
/// @file
/// An exclusive lock on an output folder for the whole of a command that
/// writes into it, so that two processes never write into one folder: an
/// advisory flock(2) on the file .dcmstress.lock in the folder, which holds
/// the holder's pid. The kernel releases the lock when the process ends in
/// any way (kill -9 too), so a dead run never leaves a folder locked; the
/// file is removed when the holder ends normally, and so is the folder if
/// the lock created it and nothing was written into it (a command refused
/// after taking the lock leaves nothing behind).

#include <filesystem>
#include <string_view>

namespace dcmstress::io {

class OutputLock {
 public:
  /// The lock file's name inside the folder (folder rules ignore it).
  static constexpr std::string_view kFileName = ".dcmstress.lock";

  /// Creates `folder` if it is missing and takes its lock, without waiting.
  /// @throws dcmstress::InputError naming `folder` and the holder's pid if
  ///   another process holds the lock, or the system's reason if the lock
  ///   file cannot be made.
  explicit OutputLock(const std::filesystem::path& folder);
  ~OutputLock();
  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  void release() noexcept;

  std::filesystem::path file_;
  int fd_ = -1;
  bool created_ = false;  ///< the folder was made for the lock (removed with it if still empty)
};

}  // namespace dcmstress::io
