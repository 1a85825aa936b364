#pragma once
// Results could not be written (a full disk, an unwritable directory): exit
// code 1, unlike bad input's 2.
#include <stdexcept>

namespace sarbench {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sarbench
