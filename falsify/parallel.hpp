#pragma once
// Runs f(0) .. f(n-1) on `jobs` threads. Each index writes only its own slot of
// the caller's output, so the results do not depend on the thread timing.
// The first exception thrown is rethrown once every thread has stopped.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace forager::falsify {

template <class F>
void parallel_for(std::size_t n, int jobs, F&& f) {
    std::atomic<std::size_t> next{0};
    std::mutex mu;
    std::exception_ptr failure;
    auto worker = [&]() {
        for (std::size_t i = next.fetch_add(1); i < n; i = next.fetch_add(1)) {
            try {
                f(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mu);
                if (!failure) failure = std::current_exception();
                next.store(n);
            }
        }
    };
    const std::size_t threads_wanted = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, jobs)));
    std::vector<std::thread> threads;
    for (std::size_t k = 1; k < threads_wanted; ++k) threads.emplace_back(worker);
    worker(); // this thread works too
    for (auto& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
}

} // namespace forager::falsify
