#pragma once
// Merging the parts of one study (`forager report part-*.jsonl`): each seed of
// each group counted once, whichever files repeat it, and every shard of a
// sharded sweep present. A line of `forager sweep --shard I/N` (N > 1) says
// which shard and seed range it belongs to ("shard": "I/N", "seeds": "A-B");
// a line without them belongs to no layout and is only checked for repeats.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace forager::sim {

// A line's place in a sharded sweep.
struct ShardTag {
    int index = 0, count = 0;                // shard I of N
    std::uint64_t first_seed = 0, last_seed = 0; // the whole sweep's seeds, inclusive
};
// From the line's "shard" ("I/N") and "seeds" ("A-B"); nothing when either is
// malformed or the range is past any study (10^12 seeds).
std::optional<ShardTag> parse_shard_tag(const std::string& shard, const std::string& seeds);
// How many seeds shard I has: A + (I - 1), A + (I - 1) + N, ... up to B.
std::uint64_t shard_size(const ShardTag& t);
// The first `most` seeds of shard I that are not in `have`, in order (the
// shard is walked, never stored: a study may have millions of seeds).
std::vector<std::uint64_t> absent_seeds(const ShardTag& t, const std::set<std::uint64_t>& have, std::size_t most);

// What read_sweeps saw of the seeds, file by file.
struct SweepMerge {
    // One sharded sweep of one group: the seeds read of each of its shards, and where.
    struct Study {
        ShardTag layout;                                // its seed range and N (index unused)
        std::map<int, std::set<std::uint64_t>> seeds_of; // shard -> its seeds read
        std::map<int, std::set<std::string>> files_of;   // shard -> the files its lines are in
    };
    // (group, seed) -> the file that counted it, and the line's content hash
    // (without wall time and shard tags): what tells a repeat from another mission
    std::map<std::pair<std::string, std::uint64_t>, std::pair<std::string, std::size_t>> file_of;
    std::map<std::tuple<std::string, std::string, std::string>, std::vector<std::uint64_t>> repeats; // (group, counted in, repeated in) -> seeds
    // the same, for a seed whose lines differ (other durations, options or builds:
    // not one study); the first is counted, as for a repeat
    std::map<std::tuple<std::string, std::string, std::string>, std::vector<std::uint64_t>> conflicts;
    std::map<std::tuple<std::string, std::uint64_t, std::uint64_t, int>, Study> studies; // (group, A, B, N) -> its shards
    std::vector<std::string> files; // every file read, in order
};

// Notes `seed` of `group` read in `file` (with its shard, if the line has one)
// and `content`, the hash of the line without wall time and shard tags.
// False when the group's seed was counted already: the caller skips the line.
// With the same content it is a repeat (a part given twice, a rerun); with
// other content a conflict, which merge_problems names apart.
bool note_seed(SweepMerge& m, const std::string& group, std::uint64_t seed, const std::string& file,
               const std::optional<ShardTag>& tag, std::size_t content);

// One line per repeated or conflicting seed set (naming both files) and per missing or
// incomplete shard (naming the shard, its seeds and the files read); none
// when the parts make whole studies with no seed twice.
std::vector<std::string> merge_problems(const SweepMerge& m);

} // namespace forager::sim
