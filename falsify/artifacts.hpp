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
//   summary.txt        the table format_summary prints.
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

// Writes NNN-PROPERTY.toml, .csv, .svg (and the counterexample) into opt.out (the mission is run
// once more, with its trace and recording).
void write_failure(const FalsifyOptions& opt, const RunSettings& rs, const Reported& r);

// results.csv and summary.txt.
void write_results(const FalsifyOptions& opt, const FalsifyResult& res);

} // namespace forager::falsify
