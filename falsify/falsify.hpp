#pragma once
// forager falsify: search a space of worlds for missions that violate a
// property, shrink each violation to a small scenario, measure how flaky it
// is and tell a chart-logic failure from a physical one (docs/falsify.md).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "falsify/shrink.hpp"
#include "falsify/trial.hpp"
#include "verify/abstract_run.hpp"

namespace forager::falsify {

struct FalsifyOptions {
    std::string chart = "fixed";      // the chart under test
    std::string space;                 // the space file
    std::string properties;            // "inside" or "inside,no-stuck" or "cover:12"
    int budget = 100;                  // simulations per trial
    double duration_s = 0;             // > 0: every mission this long; else the space's
    std::vector<Method> methods{Method::Corners, Method::Uniform, Method::Cem}; // side by side, in this order
    int trials = 1;                    // per method
    int jobs = 1;                      // missions in parallel
    int shard_index = 1, shard_count = 1; // run trials I, I + N, ... of 1..trials
    std::uint64_t seed = 1;            // fixes every trial's stream
    bool all = false;                  // go on after a trial's first violation
    int flaky_seeds = 20;              // noise seeds the shrunk scenario is rerun under
    int shrink_budget = 150;           // missions per shrinking
    std::string out;                   // the folder written
    std::string command;               // the command line, for the files' headers
};

// One violation, shrunk, measured and classified.
struct Reported {
    int number = 0;             // NNN in the file names, from 1
    Method method = Method::Cem; // the method whose trial found it
    int trial = 0;              // that trial (1-based)
    Found found;                // the violation as found
    Shrunk shrunk;              // ... and shrunk
    int flaky_failed = 0, flaky_runs = 0; // reruns under other noise seeds that fail the same property
    sim::Margin margin;         // the property's margin in the shrunk scenario
    verify::AbstractVerdict verdict; // chart-logic, assumption or physical (the checker's replay)
    std::string counterexample; // chart-logic: the checker's counterexample as numbered steps (verify::format)
    std::string counterexample_json; // ... and as forager check --trace-dir writes it (forager replay, forager dot --highlight)
    std::string property;       // its name
    std::string file;           // "001-inside" (the folder's NNN-PROPERTY.toml, .csv, .svg)
};

// "chart-logic (livelock)", "physical", or "coverage goal" for cover:ROW.
std::string class_text(const Reported& r);
// "fails under 3 of 20 other noise seeds (95% CI 5-36%)", "not rerun" when --flaky 0.
std::string flakiness_text(const Reported& r);

struct FalsifyResult {
    std::vector<TrialResult> trials; // this shard's, method by method
    std::vector<Reported> failures;  // the first of each trial (with --all: of each property in each trial)
};

struct Progress {
    std::size_t trials_done = 0, trials_total = 0; // trials of this shard, over every method
    int simulations = 0; // in the running trial
    int budget = 0;      // simulations per trial
    const char* stage = ""; // "search", "shrink", ...
};

// The folder a run writes: refused if it exists and is not empty, and removed
// (or emptied, if it was there before) unless the run keeps it.
class OutputFolder {
public:
    explicit OutputFolder(const std::string& path); // throws std::invalid_argument
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;
    ~OutputFolder();
    void keep() { kept_ = true; }

private:
    std::string path_;     // the folder
    bool created_ = false; // this run made it
    bool kept_ = false;    // the run finished: leave what it wrote
};

// Throws sim::ScenarioError for a bad space file, std::invalid_argument for a
// bad option or an --out folder that is not empty; a run that fails midway
// leaves no folder behind.
FalsifyResult run_falsify(const FalsifyOptions& opt, const std::function<void(const Progress&)>& progress = nullptr);

// What the summary says of one violation: its property, its file stem and its
// line (kept in a shard's record, falsify/shards.hpp, for the merged summary).
struct SummaryLine {
    std::string property; // its name ("inside", "cover:12")
    std::string file;     // "001-inside"
    std::string text;     // "001-inside.toml  cem trial 1, simulation 4: margin ...\n"
};
std::vector<SummaryLine> summary_lines(const FalsifyResult& r);

// The trials' table, method by method: falsified k/n with Wilson's 95% interval,
// mean simulations to the first violation, wall time and the search's share of it;
// then the coverage goals and the violations.
std::string format_summary(const FalsifyOptions& opt, const FalsifyResult& r);
// The same from the trials and violation lines alone (as merged from shards).
std::string format_summary(const FalsifyOptions& opt, const std::vector<TrialResult>& trials, const std::vector<SummaryLine>& failures);

} // namespace forager::falsify
