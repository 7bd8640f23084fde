#pragma once
// The shards of one falsify study, merged. A run with --shard I/N (N > 1)
// leaves trials.jsonl in its folder, written last (so its presence says the
// shard finished): a first line with the study's options and the shard, then
// one line per trial (method, trial, simulations, the first violation's
// simulation, wall times) and one per violation (its number, property, file
// and summary line). `forager falsify --merge DIR...` reads them back into
// the summary one unsharded run prints: each trial's stream is fixed by
// (seed, method, trial), so the merged summary does not depend on N but for
// the wall times.
#include <string>
#include <vector>

#include "falsify/falsify.hpp"

namespace forager::falsify {

// trials.jsonl's text for this shard's result.
std::string shard_record(const FalsifyOptions& opt, const FalsifyResult& r);

struct MergedShards {
    FalsifyOptions opt;                // the study's options, as of one unsharded run
    std::vector<TrialResult> trials;   // every shard's, method by method, trial by trial
    std::vector<SummaryLine> failures; // every shard's violations, by number
    std::vector<std::string> notes;    // a shard read twice (the first folder counts), naming both folders
};

// Reads DIR/trials.jsonl of each folder. Throws std::runtime_error naming the
// folder for one with no record (not finished), one of another study or of
// another N, and naming a missing shard with the folders read.
MergedShards merge_shards(const std::vector<std::string>& dirs);

} // namespace forager::falsify
