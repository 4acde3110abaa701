#include "dcmstress/io/line_reader.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "dcmstress/input_error.hpp"

namespace dcmstress::io {
namespace {

int open_for_reading(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(file.string() + ": is a folder, not a file");
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(file.string() + ": cannot open this file: " + std::strerror(errno));
  return fd;
}

/// read(2) or pread(2) at `offset` (when >= 0), retried on EINTR.
std::size_t read_some(int fd, char* data, std::size_t size, const std::filesystem::path& file, off_t offset = -1) {
  for (;;) {
    const ssize_t n = offset < 0 ? ::read(fd, data, size) : ::pread(fd, data, size, offset);
    if (n >= 0) return static_cast<std::size_t>(n);
    if (errno != EINTR) throw InputError(file.string() + ": cannot read this file: " + std::strerror(errno));
  }
}

}  // namespace

LineReader::LineReader(const std::filesystem::path& file, std::size_t length, std::size_t max_line_length)
    : file_(file), fd_(open_for_reading(file)), left_(length), max_line_length_(max_line_length) {}

LineReader::~LineReader() { ::close(fd_); }

bool LineReader::fill() {
  if (left_ == 0) return false;
  const std::size_t old = buffer_.size();
  buffer_.resize(old + std::min(kChunk, left_));
  const std::size_t n = read_some(fd_, buffer_.data() + old, buffer_.size() - old, file_);
  buffer_.resize(old + n);
  left_ = n == 0 ? 0 : left_ - n;
  return n > 0;
}

void LineReader::throw_too_long(std::size_t length_so_far) {
  std::size_t length = length_so_far;
  for (;;) {  // count the rest of the line without keeping it
    buffer_.clear();
    begin_ = 0;
    if (!fill()) break;
    const std::size_t end = buffer_.find('\n');
    if (end != std::string::npos) {
      length += end;
      break;
    }
    length += buffer_.size();
  }
  throw InputError(file_.string() + ":" + std::to_string(line_ + 1) + ": the line has " + std::to_string(length) +
                   " characters (allowed: at most " + std::to_string(max_line_length_) + ")");
}

std::optional<std::string_view> LineReader::next() {
  std::size_t searched = begin_;
  for (;;) {
    const std::size_t end = buffer_.find('\n', searched);
    if (end != std::string::npos) return take(end, end + 1);
    if (buffer_.size() - begin_ > max_line_length_) throw_too_long(buffer_.size() - begin_);
    buffer_.erase(0, begin_);  // keep the partial line only, then read on
    begin_ = 0;
    searched = buffer_.size();
    if (!fill()) return buffer_.empty() ? std::nullopt : take(buffer_.size(), buffer_.size());
  }
}

std::optional<std::string_view> LineReader::take(std::size_t stop, std::size_t next_begin) {
  if (stop - begin_ > max_line_length_) throw_too_long(stop - begin_);
  const std::string_view line(buffer_.data() + begin_, stop - begin_);
  begin_ = next_begin;
  ++line_;
  return line;
}

std::size_t complete_lines_length(const std::filesystem::path& file) {
  const int fd = open_for_reading(file);
  try {
    const off_t size = ::lseek(fd, 0, SEEK_END);
    if (size < 0) throw InputError(file.string() + ": cannot read this file: " + std::strerror(errno));
    char buffer[LineReader::kChunk];
    for (off_t end = size; end > 0;) {
      const off_t begin = std::max<off_t>(0, end - static_cast<off_t>(sizeof buffer));
      const std::size_t n = read_some(fd, buffer, static_cast<std::size_t>(end - begin), file, begin);
      for (std::size_t k = n; k-- > 0;)
        if (buffer[k] == '\n') {
          ::close(fd);
          return static_cast<std::size_t>(begin) + k + 1;
        }
      end = begin;
    }
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  return 0;
}

}  // namespace dcmstress::io
