#pragma once
// Output files are written whole or not at all: to a temporary beside the
// target, renamed over it only once complete.
#include <string>

namespace forager {

// Throws std::runtime_error naming the path on any failure.
void write_file_atomic(const std::string& path, const std::string& content);

// Throws as write_file_atomic would if `path` cannot be written (its
// temporary is created and removed; `path` itself is not touched): a command
// with several outputs checks them all before it writes any.
void check_writable(const std::string& path);

} // namespace forager
