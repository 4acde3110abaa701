#include "dcmstress/io/file_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "dcmstress/io/text_file.hpp"

namespace dcmstress::io {

FileWriter::FileWriter(std::filesystem::path file, Mode mode)
    : file_(std::move(file)),
      written_(mode == Mode::Atomic ? std::filesystem::path(file_.string() + ".part") : file_),
      mode_(mode) {
  fd_ = ::open(written_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (mode == Mode::Append ? O_APPEND : O_TRUNC), 0644);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "writing " + file_.string());
  buffer_.reserve(kBuffer);
}

FileWriter::~FileWriter() {
  if (fd_ < 0) return;
  ::close(fd_);
  if (mode_ == Mode::Atomic) ::unlink(written_.c_str());
}

void FileWriter::flush() {
  write_all(fd_, buffer_, file_);
  buffer_.clear();
}

void FileWriter::write(std::string_view text) {
  if (buffer_.size() + text.size() > kBuffer) flush();
  if (text.size() > kBuffer) {
    write_all(fd_, text, file_);
    return;
  }
  buffer_ += text;
}

void FileWriter::commit() {
  flush();
  const int fd = fd_;
  fd_ = -1;
  const auto fail = [&](int error) {
    if (mode_ == Mode::Atomic) ::unlink(written_.c_str());
    throw std::system_error(error, std::generic_category(), "writing " + file_.string());
  };
  if (::close(fd) != 0) fail(errno);
  if (mode_ == Mode::Atomic && ::rename(written_.c_str(), file_.c_str()) != 0) fail(errno);
}

}  // namespace dcmstress::io
