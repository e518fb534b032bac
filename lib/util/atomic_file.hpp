#pragma once
// Writes a file atomically: the bytes go to a temporary file beside the target (its name carries
// the process id), which is then renamed over it, so a reader never sees a half-written file and an
// interrupted writer leaves the old one. Creates the parent directories. std::runtime_error or
// std::filesystem::filesystem_error when the file cannot be written.
#include <string>
#include <string_view>

namespace m2m {

void write_file_atomic(const std::string& path, std::string_view bytes);

}  // namespace m2m
