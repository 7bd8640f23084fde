#include "falsify/shards.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace forager::falsify {
namespace {
// Every option that decides the study's trials: two shards of one study agree on all of them.
nlohmann::json study_of(const FalsifyOptions& o) {
    nlohmann::json methods = nlohmann::json::array();
    for (Method m : o.methods) methods.push_back(method_name(m));
    return {{"chart", o.chart},   {"space", o.space},        {"property", o.properties},
            {"budget", o.budget}, {"time", o.duration_s},     {"methods", methods},
            {"trials", o.trials}, {"seed", o.seed},           {"all", o.all},
            {"flaky", o.flaky_seeds}, {"shrink_budget", o.shrink_budget}};
}

FalsifyOptions options_of(const nlohmann::json& s) {
    FalsifyOptions o;
    o.chart = s.at("chart").get<std::string>();
    o.space = s.at("space").get<std::string>();
    o.properties = s.at("property").get<std::string>();
    o.budget = s.at("budget").get<int>();
    o.duration_s = s.at("time").get<double>();
    o.methods.clear();
    for (const auto& name : s.at("methods")) {
        const auto m = method_from(name.get<std::string>());
        if (!m) throw std::runtime_error("method '" + name.get<std::string>() + "' is not corners, uniform or cem");
        o.methods.push_back(*m);
    }
    o.trials = s.at("trials").get<int>();
    o.seed = s.at("seed").get<std::uint64_t>();
    o.all = s.at("all").get<bool>();
    o.flaky_seeds = s.at("flaky").get<int>();
    o.shrink_budget = s.at("shrink_budget").get<int>();
    return o;
}

// One shard's record, read back.
struct Shard {
    std::string dir;                                 // its folder
    nlohmann::json study;                            // study_of its options
    int index = 0, count = 0;                        // shard I of N
    std::vector<TrialResult> trials;                 // its trials
    std::vector<std::pair<int, SummaryLine>> failures; // (number, line) of its violations
};

TrialResult trial_of(const nlohmann::json& t) {
    TrialResult r;
    const auto m = method_from(t.at("method").get<std::string>());
    if (!m) throw std::runtime_error("method '" + t.at("method").get<std::string>() + "' is not corners, uniform or cem");
    r.settings.method = *m;
    r.settings.trial = t.at("trial").get<int>();
    r.simulations = t.at("simulations").get<int>();
    if (const int first = t.at("first").get<int>(); first > 0) r.found.push_back(Found{{}, first, -1, 0});
    r.wall_s = t.at("wall_s").get<double>();
    r.search_s = t.at("search_s").get<double>();
    return r;
}

// One line of trials.jsonl into the shard; false when it is none of the three kinds.
bool read_line(Shard& sh, const nlohmann::json& j) {
    if (j.contains("study")) {
        sh.study = j.at("study");
        if (std::sscanf(j.at("shard").get<std::string>().c_str(), "%d/%d", &sh.index, &sh.count) != 2) return false;
    } else if (j.contains("trial")) {
        sh.trials.push_back(trial_of(j.at("trial")));
    } else if (j.contains("failure")) {
        const auto& f = j.at("failure");
        sh.failures.push_back({f.at("number").get<int>(),
                               {f.at("property").get<std::string>(), f.at("file").get<std::string>(), f.at("text").get<std::string>()}});
    } else {
        return false;
    }
    return true;
}

Shard read_shard(const std::string& dir) {
    const std::string file = (std::filesystem::path(dir) / "trials.jsonl").string();
    std::ifstream in(file);
    if (!in) throw std::runtime_error(dir + ": no trials.jsonl: not a finished shard of forager falsify --shard I/N (still running, or stopped: run it again)");
    Shard sh;
    sh.dir = dir;
    int line_no = 0;
    for (std::string line; std::getline(in, line);) {
        ++line_no;
        const auto bad = [&](const std::string& why) { return std::runtime_error(file + ":" + std::to_string(line_no) + ": " + why); };
        const auto j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_discarded() || !j.is_object()) throw bad("not JSON");
        try {
            if (!read_line(sh, j)) throw bad("not a study, trial or failure line");
        } catch (const nlohmann::json::exception& e) {
            throw bad(std::string("a field is missing or has the wrong type (") + e.what() + ")");
        }
    }
    if (sh.count < 1 || sh.index < 1 || sh.index > sh.count) throw std::runtime_error(file + ": no study line with a shard I/N");
    return sh;
}

// The first option two records disagree on, as "budget 30 against 20".
std::string difference(const nlohmann::json& a, const nlohmann::json& b) {
    for (const auto& [key, value] : a.items())
        if (!b.contains(key) || b.at(key) != value) return key + " " + value.dump() + " against " + (b.contains(key) ? b.at(key).dump() : "none");
    return "options";
}
} // namespace

std::string shard_record(const FalsifyOptions& opt, const FalsifyResult& r) {
    std::string out = nlohmann::json{{"study", study_of(opt)}, {"shard", std::to_string(opt.shard_index) + "/" + std::to_string(opt.shard_count)}}.dump() + "\n";
    for (const auto& t : r.trials)
        out += nlohmann::json{{"trial", {{"method", method_name(t.settings.method)}, {"trial", t.settings.trial}, {"simulations", t.simulations},
                                         {"first", t.falsified() ? t.found.front().simulation : 0}, {"wall_s", t.wall_s}, {"search_s", t.search_s}}}}
                   .dump() + "\n";
    const auto lines = summary_lines(r);
    for (std::size_t i = 0; i < lines.size(); ++i)
        out += nlohmann::json{{"failure", {{"number", r.failures[i].number}, {"property", lines[i].property}, {"file", lines[i].file}, {"text", lines[i].text}}}}
                   .dump() + "\n";
    return out;
}

namespace {
// Each shard once (a second folder of a shard is noted), all of 1..N there.
std::map<int, Shard> shards_of(const std::vector<std::string>& dirs, std::vector<std::string>& notes) {
    std::map<int, Shard> by_index;
    std::string read;
    for (const auto& dir : dirs) {
        Shard sh = read_shard(dir);
        read += (read.empty() ? "" : ", ") + dir;
        if (!by_index.empty()) {
            const Shard& first = by_index.begin()->second;
            if (sh.study != first.study)
                throw std::runtime_error(dir + ": another study than " + first.dir + " (" + difference(sh.study, first.study) + ")");
            if (sh.count != first.count)
                throw std::runtime_error(dir + ": shard " + std::to_string(sh.index) + "/" + std::to_string(sh.count) + ", but " + first.dir +
                                         " is of " + std::to_string(first.count) + " shards");
        }
        const auto [it, fresh] = by_index.emplace(sh.index, sh);
        if (!fresh)
            notes.push_back("shard " + std::to_string(sh.index) + "/" + std::to_string(sh.count) + " twice: in " + it->second.dir + " and " +
                            dir + " (counted once, from " + it->second.dir + ")");
    }
    const int n = by_index.begin()->second.count;
    for (int i = 1; i <= n; ++i)
        if (!by_index.count(i)) throw std::runtime_error("shard " + std::to_string(i) + "/" + std::to_string(n) + " is missing: not among " + read);
    return by_index;
}
} // namespace

MergedShards merge_shards(const std::vector<std::string>& dirs) {
    if (dirs.empty()) throw std::invalid_argument("--merge: no folder given");
    MergedShards m;
    const std::map<int, Shard> shards = shards_of(dirs, m.notes);
    m.opt = options_of(shards.begin()->second.study);
    std::vector<std::pair<int, SummaryLine>> failures;
    for (const auto& [index, sh] : shards) {
        m.trials.insert(m.trials.end(), sh.trials.begin(), sh.trials.end());
        failures.insert(failures.end(), sh.failures.begin(), sh.failures.end());
    }
    // In the order one unsharded run has them: method by method, trial by trial; violations by number.
    const auto method_index = [&](Method x) { return std::find(m.opt.methods.begin(), m.opt.methods.end(), x) - m.opt.methods.begin(); };
    std::stable_sort(m.trials.begin(), m.trials.end(), [&](const TrialResult& a, const TrialResult& b) {
        return std::pair(method_index(a.settings.method), a.settings.trial) < std::pair(method_index(b.settings.method), b.settings.trial);
    });
    std::stable_sort(failures.begin(), failures.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& f : failures) m.failures.push_back(std::move(f.second));
    return m;
}

} // namespace forager::falsify
