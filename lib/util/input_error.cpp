#include "util/input_error.hpp"

namespace m2m {

void throw_input_error(const std::string& file, int line, const std::string& what) {
  // Appended piecewise: g++ 12 warns falsely (-Wrestrict, GCC bug 105329) on "x" + std::string.
  std::string msg = file;
  if (line > 0) msg.append(":").append(std::to_string(line));
  msg.append(": ").append(what);
  throw InputError(msg);
}

}  // namespace m2m
