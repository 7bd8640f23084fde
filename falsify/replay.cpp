#include "falsify/replay.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "falsify/artifacts.hpp"
#include "falsify/evaluate.hpp"
#include "falsify/parallel.hpp"
#include "statecharts/charts.hpp"

namespace forager::falsify {
namespace {
std::vector<std::string> scenario_files(const std::string& path) {
    namespace fs = std::filesystem;
    if (!fs::exists(path)) throw std::runtime_error(path + ": no such file or folder");
    if (!fs::is_directory(path)) return {path};
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(path))
        if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw std::runtime_error(path + ": no .toml scenario in it");
    return files;
}

Replayed replay_one(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(file + ": cannot open the scenario file");
    std::ostringstream text;
    text << in.rdbuf();
    const Header h = read_header(text.str(), file);
    const auto chart = make_chart(h.chart, ExitMode::BackoffTurn);
    const RunSettings rs{h.chart, parse_properties(h.property, chart->graph()), &chart->graph()};
    const Outcome o = evaluate(text.str(), file, rs);
    if (!o.valid) throw std::runtime_error(o.error);
    Replayed r{file, h.chart, h.property, h.expected, o.score, o.violated >= 0};
    return r;
}
} // namespace

std::vector<Replayed> replay_scenarios(const std::string& path, int jobs) {
    const auto files = scenario_files(path);
    // Read every header first: a bad file is reported before any mission runs.
    for (const auto& f : files) {
        std::ifstream in(f, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        read_header(text.str(), f);
    }
    std::vector<Replayed> out(files.size());
    parallel_for(files.size(), jobs, [&](std::size_t i) { out[i] = replay_one(files[i]); });
    return out;
}

std::string format_replay(const std::vector<Replayed>& r) {
    std::ostringstream o;
    char buf[512];
    int ok = 0;
    for (const auto& x : r) {
        ok += x.as_expected() ? 1 : 0;
        std::snprintf(buf, sizeof buf, "%s: %s %s %s (margin %.6f)%s\n", x.file.c_str(), x.chart.c_str(), x.property.c_str(),
                      x.fails ? "still fails" : "now holds", x.margin,
                      x.as_expected() ? "" : (" -- VERDICT CHANGED: expected " + x.expected).c_str());
        o << buf;
    }
    o << ok << " of " << r.size() << " as expected\n";
    return o.str();
}

} // namespace forager::falsify
