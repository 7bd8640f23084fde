#pragma once
// The one way forager smc runs missions: items 0 .. n-1 in batches of four a
// thread, each batch in parallel, then read in order. Where a rule stops, and
// what is written, therefore never depends on the threads.
#include <algorithm>
#include <atomic>
#include <cstddef>

#include "falsify/parallel.hpp"

namespace forager::smc {

enum class BatchEnd { Done, Enough, Stopped }; // all read; `read` said enough; the stop flag was set before a batch

// Items a batch: four a thread, for little waiting at a batch's end and few
// missions run past the one a rule stops at. Slot i % batch_size(jobs) is
// free again once item i is read: a caller may keep only one batch.
inline std::size_t batch_size(int jobs) { return 4 * static_cast<std::size_t>(std::max(1, jobs)); }

// run(i) computes item i (from any thread, writing only its own slot);
// read(i), on this thread and in order, returns true to read no further.
template <class Run, class Read>
BatchEnd in_batches(std::size_t n, int jobs, const std::atomic<bool>* stop, Run&& run, Read&& read) {
    const std::size_t batch = batch_size(jobs);
    for (std::size_t first = 0; first < n; first += batch) {
        if (stop != nullptr && stop->load()) return BatchEnd::Stopped;
        const std::size_t count = std::min(batch, n - first);
        falsify::parallel_for(count, jobs, [&](std::size_t i) { run(first + i); });
        for (std::size_t i = first; i < first + count; ++i)
            if (read(i)) return BatchEnd::Enough;
    }
    return BatchEnd::Done;
}

} // namespace forager::smc
