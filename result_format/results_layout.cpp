#include "result_format/results_layout.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "result_format/output_error.hpp"

namespace sarbench {

namespace fs = std::filesystem;

void write_file_atomically(const fs::path& path, const std::string& text) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw OutputError("cannot write " + path.string() + ": it is a directory");
  const fs::path tmp = path.string() + ".tmp";
  // Any failure leaves neither the temporary nor a torn target behind.
  const auto fail = [&](const std::string& what, int err) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw OutputError(what + ": " + std::strerror(err));
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int err = errno;
    throw OutputError("cannot write " + path.string() + " (creating " + tmp.string() + "): " + std::strerror(err));
  }
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      fail("cannot write " + path.string(), err);
    }
    done += static_cast<std::size_t>(n);
  }
  // fsync: a full or failing disk may report only here (or at close).
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    const int err = errno;
    ::close(fd);
    fail("cannot write " + path.string(), err);
  }
  if (::close(fd) != 0) fail("cannot write " + path.string(), errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0)
    fail("cannot rename " + tmp.string() + " to " + path.string(), errno);
}

}  // namespace sarbench
