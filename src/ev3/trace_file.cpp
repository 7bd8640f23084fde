#include "ev3/trace_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace forager::ev3 {
namespace {
std::string tmp_of(const TraceFile& t) { return t.path + ".tmp"; }
[[noreturn]] void fail(TraceFile& t, const char* what) {
    const std::string why = errno != 0 ? std::strerror(errno) : "write failed";
    const std::string path = t.path;
    discard_trace(t);
    throw std::runtime_error(std::string("cannot ") + what + " trace '" + path + "': " + why);
}
} // namespace

void open_trace(TraceFile& t, const std::string& path) {
    t.path = path;
    errno = 0;
    t.out.open(tmp_of(t), std::ios::trunc);
    if (!t.out) fail(t, "write");
    t.out << trace_csv_header();
    if (!t.out) fail(t, "write");
}

void append_trace(TraceFile& t, const TraceRow& row) {
    errno = 0;
    write_trace_row(t.out, row);
    if (!t.out) fail(t, "write");
}

void finish_trace(TraceFile& t) {
    errno = 0;
    t.out.close();
    if (!t.out) fail(t, "write");
    if (std::rename(tmp_of(t).c_str(), t.path.c_str()) != 0) fail(t, "rename");
    t.path.clear();
}

void discard_trace(TraceFile& t) noexcept {
    if (t.path.empty()) return;
    if (t.out.is_open()) t.out.close();
    std::remove(tmp_of(t).c_str());
    t.path.clear();
}

} // namespace forager::ev3
