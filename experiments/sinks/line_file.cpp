#include "experiments/sinks/line_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "result_format/output_error.hpp"

namespace sarbench {

LineFile::LineFile(std::string path, bool truncate) : path_(std::move(path)) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (truncate ? O_TRUNC : O_APPEND);
  fd_ = ::open(path_.c_str(), flags, 0644);
  if (fd_ < 0) throw OutputError("cannot open " + path_ + " for writing: " + std::strerror(errno));
}

LineFile::~LineFile() {
  if (fd_ >= 0) {
    try {
      flush();
    } catch (...) {
      // Destructors must not throw; the caller's own flush reports errors.
    }
    ::close(fd_);
  }
}

void LineFile::append(const std::string& lines) { buffer_ += lines; }

void LineFile::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      // Keep what was not written out of the file: cut back to the last
      // whole line so the file stays resumable.
      if (done > 0) {
        const std::size_t keep = buffer_.rfind('\n', done - 1);
        const off_t end = ::lseek(fd_, 0, SEEK_END);
        if (end >= 0) {
          const off_t torn = static_cast<off_t>(done - (keep == std::string::npos ? 0 : keep + 1));
          if (::ftruncate(fd_, end - torn) != 0) {
            // Nothing more to do: resume cuts a torn last line anyway.
          }
        }
      }
      buffer_.erase(0, done);
      throw OutputError("cannot write " + path_ + ": " + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void LineFile::sync() {
  flush();
  if (::fsync(fd_) != 0 && errno != EINVAL) throw OutputError("cannot sync " + path_ + ": " + std::strerror(errno));
}

void LineFile::close() {
  sync();
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) throw OutputError("cannot close " + path_ + ": " + std::strerror(errno));
}

}  // namespace sarbench
