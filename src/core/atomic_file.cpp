#include "core/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace forager {

AtomicFile::AtomicFile(std::string path, std::string what) : path_(std::move(path)), what_(std::move(what)) {
    errno = 0;
    out_.open(path_ + ".tmp", std::ios::binary | std::ios::trunc);
    if (!out_) fail();
}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
    if (this == &other) return *this;
    discard();
    path_ = std::exchange(other.path_, std::string());
    what_ = std::move(other.what_);
    out_ = std::move(other.out_);
    return *this;
}

void AtomicFile::check() {
    if (!out_) fail();
}

void AtomicFile::commit() {
    if (!is_open()) throw std::logic_error("AtomicFile::commit: no file open (committed or discarded already)");
    errno = 0;
    out_.close();
    if (!out_ || std::rename((path_ + ".tmp").c_str(), path_.c_str()) != 0) fail();
    path_.clear();
}

void AtomicFile::discard() noexcept {
    if (path_.empty()) return;
    if (out_.is_open()) out_.close();
    std::remove((path_ + ".tmp").c_str());
    path_.clear();
}

void AtomicFile::fail() {
    // errno first: the message's allocations may change it.
    const int err = errno;
    const std::string why = err != 0 ? std::strerror(err) : "write failed";
    const std::string message = "cannot write " + (what_.empty() ? "" : what_ + " ") + "'" + path_ + "': " + why;
    discard();
    throw std::runtime_error(message);
}

void write_file_atomic(const std::string& path, const std::string& content) {
    AtomicFile file(path);
    file.out() << content;
    file.check();
    file.commit();
}

void check_writable(const std::string& path) {
    AtomicFile probe(path);
    probe.discard();
}

} // namespace forager
