#pragma once
// Concatenates strings piecewise into one (cheaper than chains of operator+ for messages).
#include <string>

namespace m2m {

template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(parts), ...);
  return s;
}

}  // namespace m2m
