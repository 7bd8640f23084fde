#include "ev3/safety.hpp"

#include <csignal>
#include <cstring>
#include <stdexcept>
#include <fcntl.h>
#include <unistd.h>

namespace forager::ev3 {
namespace {

constexpr int kMaxMotors = 3;
constexpr std::size_t kMaxPath = 512;
char g_paths[kMaxMotors][kMaxPath];
int g_count = 0;
volatile std::sig_atomic_t g_stop_signal = 0;

void on_stop_signal(int sig) {
    if (g_stop_signal != 0) {
        // Asked twice: the loop may be stuck, so stop here and leave.
        emergency_stop();
        _exit(128 + sig);
    }
    g_stop_signal = sig;
}

void on_crash(int sig) {
    emergency_stop();
    static const char msg[] = "forager-ev3: crashed; motors stopped\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

void handle(int sig, void (*fn)(int)) {
    struct sigaction sa {};
    sa.sa_handler = fn;
    sigemptyset(&sa.sa_mask);
    // No SA_RESTART: the loop's sleep returns at once on a stop signal.
    sa.sa_flags = 0;
    ::sigaction(sig, &sa, nullptr);
}

} // namespace

void arm_emergency_stop(const std::vector<std::string>& command_paths) {
    g_count = 0;
    for (const std::string& p : command_paths) {
        if (g_count == kMaxMotors || p.size() >= kMaxPath)
            throw std::invalid_argument("motor path too long for the emergency stop: " + p);
        std::memcpy(g_paths[g_count], p.c_str(), p.size() + 1);
        ++g_count;
    }
}

void emergency_stop() noexcept {
    for (int i = 0; i < g_count; ++i) {
        const int fd = ::open(g_paths[i], O_WRONLY | O_TRUNC | O_CLOEXEC);
        if (fd < 0) continue;
        [[maybe_unused]] const ssize_t n = ::write(fd, "stop", 4);
        ::close(fd);
    }
}

void install_safety() {
    for (int sig : {SIGINT, SIGTERM}) handle(sig, on_stop_signal);
    // Started under nohup (SIGHUP ignored): the user means it to outlive the session.
    struct sigaction hup {};
    if (::sigaction(SIGHUP, nullptr, &hup) == 0 && hup.sa_handler != SIG_IGN) handle(SIGHUP, on_stop_signal);
    for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) handle(sig, on_crash);
    std::signal(SIGPIPE, SIG_IGN);
    // Over a file-size limit the trace write fails (EFBIG): the run ends as on
    // any trace error, motors stopped, instead of being killed by SIGXFSZ.
    std::signal(SIGXFSZ, SIG_IGN);
}

int stop_signal() { return g_stop_signal; }

} // namespace forager::ev3
