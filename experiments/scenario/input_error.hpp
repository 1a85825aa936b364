#pragma once
// Errors in user input (scenario files, command-line values). They carry
// the file and the JSON pointer so the CLI can print one precise line and
// exit with code 2.
#include <stdexcept>
#include <string>

namespace sarbench {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string pointer, const std::string& problem)
      : std::runtime_error(format(file, pointer, problem)),
        file_(std::move(file)),
        pointer_(std::move(pointer)),
        problem_(problem) {}

  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& problem() const { return problem_; }

 private:
  static std::string format(const std::string& file, const std::string& pointer, const std::string& problem) {
    std::string s = file.empty() ? std::string("<input>") : file;
    s += ": ";
    if (!pointer.empty()) s += pointer + ": ";
    return s + problem;
  }
  std::string file_, pointer_, problem_;
};

}  // namespace sarbench
