#pragma once
// An append-only file written with write(2), in whole lines: each flush
// hands the kernel complete lines only, so a crash leaves at most one torn
// final line (which resume cuts off). Errors (full disk, EFBIG under a file
// size limit) throw OutputError naming the file.
#include <string>

namespace sarbench {

class LineFile {
 public:
  // truncate: start a new file; otherwise append to an existing one.
  LineFile(std::string path, bool truncate);
  ~LineFile();
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;

  void append(const std::string& lines);  // buffered
  void flush();                           // hands the buffer to the kernel
  void sync();                            // flush + fsync
  void close();
  std::size_t buffered() const { return buffer_.size(); }

 private:
  std::string path_;
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace sarbench
