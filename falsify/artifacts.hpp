#pragma once
// What falsify leaves in its folder, every file written whole or not at all:
//   NNN-PROPERTY.toml  the shrunk scenario: `forager sim --scenario` replays it,
//                      its header says the command, chart, property, margin,
//                      class, flakiness and the expected verdict;
//   NNN-PROPERTY.csv   its trace (forager sim --trace), NNN-PROPERTY.svg its picture;
//   NNN-PROPERTY-counterexample.json  for a chart-logic failure, the checker's
//                      counterexample as forager check --trace-dir writes it;
//   results.csv        one row per trial in ARCH-COMP's validation form
//                      (system, property, simulations, time, falsified, input, ...);
//   summary.txt        the table format_summary prints;
//   trials.jsonl       with --shard I/N (N > 1), written last: the shard's record
//                      that forager falsify --merge reads (falsify/shards.hpp).
#include <string>

#include "falsify/falsify.hpp"

namespace forager::falsify {

// What the corpus replay reads back: the scenario's `chart` key and the
// header's `# property = ` and `# expected = ` lines.
struct Header {
    std::string chart;    // the chart the scenario is replayed with
    std::string property; // the property it is judged by
    std::string expected; // "fails" or "holds"
};
// Reads them from a scenario written by falsify (or kept in scenarios/found/);
// throws std::runtime_error (sim::ScenarioError) naming the file and what is missing.
Header read_header(const std::string& text, const std::string& file);

// The scenario file's text: the header, then the shrunk scenario.
std::string scenario_file(const FalsifyOptions& opt, const Reported& r);

// What the shrunk mission's last run keeps: its trace (written as
// opt.out/NNN-PROPERTY.csv when the mission ends), its recording and its predicates.
sim::MissionOptions failure_outputs(const FalsifyOptions& opt, const Reported& r);

// Writes NNN-PROPERTY.toml, .svg (from `last`, the run failure_outputs asked
// for) and a chart-logic failure's counterexample into opt.out.
void write_failure(const FalsifyOptions& opt, const Reported& r, const Outcome& last);

// results.csv, summary.txt and a shard's trials.jsonl.
void write_results(const FalsifyOptions& opt, const FalsifyResult& res);

} // namespace forager::falsify
