#include "partial_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace ressort::cli {

namespace {

constexpr std::size_t buffer_size = 64 * 1024;

}  // namespace

PartialFile::PartialFile(std::filesystem::path path, std::filesystem::path shown)
    : path_(std::move(path)),
      partial_(path_.string() + ".partial"),
      shown_(shown.empty() ? path_ : std::move(shown)) {
  fd_ = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) fail("cannot create", errno);
  buffer_.reserve(buffer_size);
}

PartialFile::PartialFile(std::filesystem::path path, std::filesystem::path shown, Continue from)
    : path_(std::move(path)),
      partial_(path_.string() + ".partial"),
      shown_(shown.empty() ? path_ : std::move(shown)) {
  fd_ = ::open(partial_.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd_ < 0) fail("cannot reopen", errno);
  const off_t end = ::lseek(fd_, 0, SEEK_END);
  if (end < 0) fail("cannot reopen", errno);
  if (static_cast<std::uint64_t>(end) < from.bytes) {
    ::close(std::exchange(fd_, -1));
    throw std::runtime_error(shown_.string() + ".partial holds " + std::to_string(end) +
                             " bytes, fewer than the checkpoint's " + std::to_string(from.bytes));
  }
  const auto keep = static_cast<off_t>(from.bytes);
  if (::ftruncate(fd_, keep) != 0 || ::lseek(fd_, keep, SEEK_SET) != keep)
    fail("cannot reopen", errno);
  written_ = from.bytes;
  buffer_.reserve(buffer_size);
}

PartialFile::PartialFile(PartialFile&& other) noexcept
    : path_(std::move(other.path_)),
      partial_(std::move(other.partial_)),
      shown_(std::move(other.shown_)),
      fd_(std::exchange(other.fd_, -1)),
      buffer_(std::move(other.buffer_)),
      written_(other.written_) {}

PartialFile::~PartialFile() {
  // Not committed (an exception is on its way): the half-written file goes.
  if (fd_ < 0) return;
  ::close(fd_);
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
}

void PartialFile::fail(const char* what, int error) {
  throw std::runtime_error(std::string(what) + " " + shown_.string() + ": " + std::strerror(error));
}

void PartialFile::write(std::string_view text) {
  if (buffer_.size() + text.size() > buffer_size) flush();
  if (text.size() >= buffer_size) {
    write_through(text);  // one large block: written from where it is, not copied
    return;
  }
  buffer_.append(text);
}

void PartialFile::flush() {
  write_through(buffer_);
  buffer_.clear();
}

void PartialFile::write_through(std::string_view text) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot write", errno);
    data += n;
    left -= static_cast<std::size_t>(n);
    written_ += static_cast<std::uint64_t>(n);
  }
}

std::uint64_t PartialFile::sync() {
  flush();
  if (::fsync(fd_) != 0) fail("cannot write", errno);
  return written_;
}

void PartialFile::commit() {
  flush();
  const int fd = std::exchange(fd_, -1);
  // close() reports what a network file system could only find out now.
  if (::close(fd) != 0) {
    const int error = errno;
    std::error_code ec;
    std::filesystem::remove(partial_, ec);
    fail("cannot write", error);
  }
  if (::rename(partial_.c_str(), path_.c_str()) != 0) fail("cannot rename into", errno);
}

}  // namespace ressort::cli
