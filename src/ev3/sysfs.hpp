#pragma once
// Reading and writing one sysfs attribute. Every access opens, reads or writes,
// and closes the file: on a brick a kernel attribute is re-read on each open,
// and in a fake tree (plain files) a write must replace the old value, not
// append to it, so writes truncate.
#include <stdexcept>
#include <string>
#include <string_view>

namespace forager::ev3 {

// A failed access; what() names the file and the reason. `err` is the errno
// of the failed call (0 for a bad value): ENOENT or ENODEV means the attribute
// is gone, as when its device is unplugged.
struct SysfsError : std::runtime_error {
    SysfsError(const std::string& file, const std::string& why, int error = 0)
        : std::runtime_error(file + ": " + why), path(file), err(error) {}
    std::string path;
    int err;
    bool gone() const;
};

// The attribute's text without its trailing newline. Throws SysfsError.
std::string read_attr(const std::string& path);
// The attribute as an integer; throws SysfsError if it is not exactly one.
long read_long(const std::string& path);
// Replaces the attribute's value. Throws SysfsError on any failure, including
// a short write (the kernel rejects a bad value with EINVAL on write).
void write_attr(const std::string& path, std::string_view value);

bool is_dir(const std::string& path);

} // namespace forager::ev3
