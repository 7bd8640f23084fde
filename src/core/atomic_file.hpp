#pragma once
// Output files are written whole or not at all: to FILE.tmp beside the target,
// renamed over FILE only once complete. The one implementation of that rule,
// for the forager command, the simulator's trace and forager-ev3's trace.
#include <fstream>
#include <string>

namespace forager {

// A file being written. Until commit() the target is untouched; a file that is
// destroyed or discarded before it is committed leaves no FILE.tmp behind.
class AtomicFile {
public:
    AtomicFile() = default;
    // Creates FILE.tmp. `what` names the file in messages ("trace": "cannot
    // write trace 'FILE': ..."). Throws std::runtime_error.
    explicit AtomicFile(std::string path, std::string what = "");
    ~AtomicFile() { discard(); }
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    AtomicFile(AtomicFile&& other) noexcept { *this = std::move(other); }
    AtomicFile& operator=(AtomicFile&& other) noexcept;

    bool is_open() const { return !path_.empty(); }
    std::ostream& out() { return out_; }
    // Throws (and discards the temporary) if a write to out() has failed. Call
    // it right after the write: the message's reason is errno's.
    void check();
    // Closes FILE.tmp and renames it to FILE. Throws, discarding FILE.tmp
    // (std::logic_error if no file is open).
    void commit();
    // Removes FILE.tmp; never throws.
    void discard() noexcept;

private:
    [[noreturn]] void fail();
    std::string path_; // FILE; empty once committed or discarded
    std::string what_; // "trace", or "" for a plain output
    std::ofstream out_;
};

// Throws std::runtime_error naming the path on any failure.
void write_file_atomic(const std::string& path, const std::string& content);

// Throws as write_file_atomic would if `path` cannot be written (its
// temporary is created and removed; `path` itself is not touched): a command
// with several outputs checks them all before it writes any.
void check_writable(const std::string& path);

} // namespace forager
