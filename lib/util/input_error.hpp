#pragma once
// Bad input (map files, configs, command lines) is reported by throwing InputError; the command
// line turns it into one message on stderr and exit code 2. The message names the file, the line
// or key path, and what was expected.
#include <stdexcept>
#include <string>

namespace m2m {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "FILE:LINE: WHAT" (line 0 omits the line).
[[noreturn]] void throw_input_error(const std::string& file, int line, const std::string& what);

}  // namespace m2m
