#pragma once
// Replaying scenarios falsify wrote (forager falsify --replay DIR) and the
// regression corpus (scenarios/found/): each file's header names its chart,
// property and expected verdict; the replay says which still hold to it.
#include <string>
#include <vector>

namespace forager::falsify {

struct Replayed {
    std::string file;                      // the scenario
    std::string chart, property, expected; // from the header
    double margin = 0;                     // now
    bool fails = false;                    // now: margin < 0
    bool as_expected() const { return fails == (expected == "fails"); }
};

// Every *.toml in `path` (a folder, sorted by name) or the one file `path`.
// Throws std::runtime_error naming a file without a header or a bad one.
std::vector<Replayed> replay_scenarios(const std::string& path, int jobs);

// One line per file, then "N of M as expected".
std::string format_replay(const std::vector<Replayed>& r);

} // namespace forager::falsify
