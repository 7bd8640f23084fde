#pragma once
// Output files are written whole or not at all: to a temporary beside the
// target, renamed over it only once complete.
#include <string>

namespace forager {

// Throws std::runtime_error naming the path on any failure.
void write_file_atomic(const std::string& path, const std::string& content);

} // namespace forager
