#include "falsify/artifacts.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "falsify/shards.hpp"
#include "sim/svg.hpp"
#include "sim/sweep_report.hpp"

namespace forager::falsify {
namespace {
std::string path_in(const FalsifyOptions& opt, const std::string& name) {
    return (std::filesystem::path(opt.out) / name).lexically_normal().string();
}

// "# key = value" lines, the part of the header the corpus replay reads.
std::string header_value(const std::string& text, const std::string& key) {
    std::istringstream in(text);
    const std::string lead = "# " + key + " = ";
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] != '#') break; // the header ends at the first line that is not a comment
        if (line.rfind(lead, 0) == 0) return line.substr(lead.size());
    }
    return "";
}

std::string csv_field(const std::string& s) {
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}
} // namespace

Header read_header(const std::string& text, const std::string& file) {
    Header h{sim::parse_scenario(text, file).chart, header_value(text, "property"), header_value(text, "expected")};
    if (h.chart.empty()) throw std::runtime_error(file + ": no chart = \"...\" in it: which chart fails here?");
    for (const auto& [key, value] : {std::pair{"property", &h.property}, {"expected", &h.expected}})
        if (value->empty()) throw std::runtime_error(file + ": the header has no '# " + key + " = ...' line");
    if (h.expected != "fails" && h.expected != "holds")
        throw std::runtime_error(file + ": '# expected = " + h.expected + "' is neither 'fails' nor 'holds'");
    return h;
}

std::string scenario_file(const FalsifyOptions& opt, const Reported& r) {
    std::ostringstream h;
    char buf[512];
    h << "# forager falsify found this: property '" << r.property << "' of chart '" << opt.chart << "' violated.\n";
    h << "# found by: " << opt.command << "\n";
    h << "# " << method_name(r.method) << " trial " << r.trial << ", simulation " << r.found.simulation << "; shrunk ("
      << r.shrunk.status() << ", " << r.shrunk.simulations << " missions)"
      << (r.shrunk.listed ? "" : "; the layout is still drawn from the seed") << "\n";
    std::string free;
    for (const auto& f : r.shrunk.free) free += (free.empty() ? "" : ", ") + f;
    h << "# free: " << (free.empty() ? "none of the space's ranges" : free)
      << " (the failure stays at both ends of each, around the shrunk point of the space, before its layout was listed)\n";
    h << "# replay: forager sim --chart " << opt.chart << " --scenario " << path_in(opt, r.file + ".toml") << "\n";
    h << "# property = " << r.property << "\n";
    std::snprintf(buf, sizeof buf, "# margin = %.6f (at %.2f s, (%.2f, %.2f) dm: %s)\n", r.margin.value, r.margin.t, r.margin.x,
                  r.margin.y, r.margin.why.c_str());
    h << buf;
    h << "# class = " << class_text(r) << ": " << r.verdict.summary << "\n";
    h << "# flakiness = " << flakiness_text(r) << "\n";
    if (!r.counterexample.empty()) {
        h << "# the checker's counterexample for " << r.verdict.check << " (also " << r.file << "-counterexample.json):\n";
        std::istringstream steps(r.counterexample);
        for (std::string line; std::getline(steps, line);) h << "#   " << line << "\n";
    }
    h << "# expected = fails\n\n";
    return h.str() + with_top_level(r.shrunk.text, "chart", "\"" + opt.chart + "\"");
}

sim::MissionOptions failure_outputs(const FalsifyOptions& opt, const Reported& r) {
    sim::MissionOptions extra;
    extra.trace_csv = path_in(opt, r.file + ".csv");
    extra.record_every_s = 0.1;
    extra.keep_predicates = true;
    return extra;
}

void write_failure(const FalsifyOptions& opt, const Reported& r, const Outcome& last) {
    write_file_atomic(path_in(opt, r.file + ".toml"), scenario_file(opt, r));
    if (!r.counterexample_json.empty()) write_file_atomic(path_in(opt, r.file + "-counterexample.json"), r.counterexample_json);
    sim::Recording rec = last.result.recording;
    rec.title = "forager sim --chart " + opt.chart + " --scenario " + r.file + ".toml"; // its name alone: the same picture in any folder
    write_file_atomic(path_in(opt, r.file + ".svg"), sim::mission_svg(rec));
}

void write_results(const FalsifyOptions& opt, const FalsifyResult& res) {
    std::ostringstream csv;
    csv << "system,property,simulations,time,falsified,input,method,trial,seed\n";
    char buf[64];
    for (const auto& t : res.trials) {
        std::string input;
        for (const auto& f : res.failures)
            if (f.method == t.settings.method && f.trial == t.settings.trial && input.empty()) input = f.file + ".toml";
        std::snprintf(buf, sizeof buf, "%.3f", t.wall_s);
        csv << "forager-" << opt.chart << "," << csv_field(opt.properties) << "," << t.simulations << "," << buf << ","
            << (t.falsified() ? "yes" : "no") << "," << csv_field(input) << "," << method_name(t.settings.method) << ","
            << t.settings.trial << "," << opt.seed << "\n";
    }
    write_file_atomic(path_in(opt, "results.csv"), csv.str());
    write_file_atomic(path_in(opt, "summary.txt"), format_summary(opt, res));
    // Last: a shard's folder with its record is a finished one (forager falsify --merge).
    if (opt.shard_count > 1) write_file_atomic(path_in(opt, "trials.jsonl"), shard_record(opt, res));
}

} // namespace forager::falsify
