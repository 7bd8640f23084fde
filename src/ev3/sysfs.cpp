#include "ev3/sysfs.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace forager::ev3 {
namespace {
// Throws for `err`, the errno of the call that failed, read by the caller
// before anything else can change it.
[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
    throw SysfsError(path, what + ": " + std::strerror(err), err);
}
} // namespace

std::string read_attr(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        const int err = errno;
        fail(path, "cannot open", err);
    }
    // Attributes are short; sysfs hands out at most a page per read.
    char buf[4096];
    std::string text;
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int err = errno;
            ::close(fd);
            fail(path, "cannot read", err);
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
    if (fd < 0) {
        const int err = errno;
        fail(path, "cannot open for writing", err);
    }
    ssize_t n;
    do n = ::write(fd, value.data(), value.size());
    while (n < 0 && errno == EINTR);
    const int write_err = n < 0 ? errno : 0;
    const bool ok = n == static_cast<ssize_t>(value.size());
    // sysfs may report a rejected value only at close.
    const int close_err = ::close(fd) != 0 ? errno : 0;
    if (close_err != 0 && ok) fail(path, "cannot write '" + std::string(value) + "'", close_err);
    if (n < 0) fail(path, "cannot write '" + std::string(value) + "'", write_err);
    if (!ok) throw SysfsError(path, "cannot write '" + std::string(value) + "': short write");
}

bool SysfsError::gone() const { return err == ENOENT || err == ENODEV; }

bool is_dir(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

} // namespace forager::ev3
