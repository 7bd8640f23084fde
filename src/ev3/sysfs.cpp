#include "ev3/sysfs.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace forager::ev3 {
namespace {
std::string errno_text() { return std::strerror(errno); }
} // namespace

std::string read_attr(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw SysfsError(path, "cannot open: " + errno_text());
    // Attributes are short; sysfs hands out at most a page per read.
    char buf[4096];
    std::string text;
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0) {
            if (errno == EINTR) continue;
            const std::string why = errno_text();
            ::close(fd);
            throw SysfsError(path, "cannot read: " + why);
        }
        if (n == 0) break;
        text.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fd);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
}

long read_long(const std::string& path) {
    const std::string text = read_attr(path);
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
        throw SysfsError(path, "'" + text + "' is not an integer");
    return v;
}

void write_attr(const std::string& path, std::string_view value) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) throw SysfsError(path, "cannot open for writing: " + errno_text());
    ssize_t n;
    do n = ::write(fd, value.data(), value.size());
    while (n < 0 && errno == EINTR);
    const std::string why = n < 0 ? errno_text() : "short write";
    const bool ok = n == static_cast<ssize_t>(value.size());
    // sysfs may report a rejected value only at close.
    if (::close(fd) != 0 && ok) throw SysfsError(path, "cannot write '" + std::string(value) + "': " + errno_text());
    if (!ok) throw SysfsError(path, "cannot write '" + std::string(value) + "': " + why);
}

bool is_dir(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

} // namespace forager::ev3
