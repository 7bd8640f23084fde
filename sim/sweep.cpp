#include "sim/sweep.hpp"

#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/report.hpp"
#include "sim/scenario.hpp"
#include "sim/space.hpp"

namespace forager::sim {

void read_mission_lines(const std::string& path, const std::function<void(const nlohmann::json&, int)>& visit) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    std::size_t pos = 0, good_end = 0;
    int line_no = 0;
    while (pos < text.size()) {
        const std::size_t nl = text.find('\n', pos);
        if (nl == std::string::npos) break; // cut short: cut away below
        ++line_no;
        const std::string line = text.substr(pos, nl - pos);
        pos = good_end = nl + 1;
        if (line.empty()) continue;
        const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
        if (j.is_discarded() || !j.is_object() || !j.contains("seed") || !j.contains("chart") || !j["seed"].is_number_unsigned())
            throw std::runtime_error(path + ":" + std::to_string(line_no) + ": not a mission record");
        visit(j, line_no);
    }
    if (good_end < text.size()) { // an interrupted last line: cut it away
        std::ofstream trunc(path, std::ios::binary | std::ios::trunc);
        trunc.write(text.data(), static_cast<std::streamsize>(good_end));
        if (!trunc) throw std::runtime_error("cannot rewrite '" + path + "'");
    }
}

std::set<std::uint64_t> seeds_done(const std::string& out, const std::string& chart, const std::string& scenario,
                                   const std::string& faults, const std::string& strategy) {
    std::set<std::uint64_t> done;
    read_mission_lines(out, [&](const nlohmann::json& j, int) {
        if (j["chart"] == chart && j.value("scenario", std::string()) == scenario && j.value("faults", std::string()) == faults &&
            j.value("strategy", std::string()) == strategy) done.insert(j["seed"].get<std::uint64_t>());
    });
    return done;
}

std::string strategy_label(const std::optional<WanderMode>& wander, const std::optional<ExitMode>& exit_home) {
    std::string s;
    if (wander && *wander == WanderMode::RandomMoves) s = "wander=random-moves";
    if (wander && *wander == WanderMode::Ballistic) s = "wander=ballistic";
    if (wander && *wander == WanderMode::Persistent) s = "wander=persistent";
    if (wander && *wander == WanderMode::Levy) s = "wander=levy";
    if (exit_home && *exit_home == ExitMode::EdgeFollow)
        s += (s.empty() ? "" : " ") + std::string("exit-home=") + exit_mode_name(*exit_home);
    return s;
}

nlohmann::json sweep_record(const SweepOptions& opt, std::uint64_t seed) {
    Scenario sc = mission_scenario(opt.space, opt.scenario, seed, &seed);
    if (opt.wander) sc.params.wander = *opt.wander;
    if (opt.exit_home) sc.params.exit_home = *opt.exit_home;
    MissionOptions mo;
    mo.chart = opt.chart;
    mo.duration_s = opt.duration_s > 0 ? opt.duration_s : sc.duration_s;
    mo.faults = opt.faults;
    if (!opt.trace_dir.empty()) mo.trace_csv = opt.trace_dir + "/" + std::to_string(seed) + ".csv";
    if (!opt.space.empty() && !opt.faults.any()) mo.faults = sc.faults; // the point's own, unless the command line says
    nlohmann::json j = report_json(run_mission(sc.arena, sc.params, sc.robot, mo));
    j["scenario"] = opt.space.empty() ? opt.scenario : opt.space; // a space's missions group under its file
    j["duration_s"] = mo.duration_s;
    j["faults"] = faults_label(opt.faults);
    j["strategy"] = strategy_label(opt.wander, opt.exit_home);
    if (opt.shard_count > 1) { // the study's layout, for forager report to name a missing shard (sim/sweep_merge.hpp)
        j["shard"] = std::to_string(opt.shard_index) + "/" + std::to_string(opt.shard_count);
        j["seeds"] = std::to_string(opt.first_seed) + "-" + std::to_string(opt.last_seed);
    }
    return j;
}

namespace {
// The seeds of this shard not yet in the file, in order.
std::vector<std::uint64_t> seeds_to_run(const SweepOptions& opt, const std::set<std::uint64_t>& done) {
    std::vector<std::uint64_t> todo;
    for (std::uint64_t s = opt.first_seed + static_cast<std::uint64_t>(opt.shard_index - 1); s <= opt.last_seed;
         s += static_cast<std::uint64_t>(opt.shard_count))
        if (!done.count(s)) todo.push_back(s);
    return todo;
}

// Lines finished in any order go out in seed order: the file is the same
// whatever the thread timing. Callers hold the sweep's mutex.
struct InOrder {
    std::ofstream& out;
    std::map<std::size_t, std::string> finished{}; // index in todo -> its line, until written in order
    std::size_t written = 0;                       // lines written so far, = the next index to write

    void add(std::size_t i, std::string line) {
        finished[i] = std::move(line);
        while (!finished.empty() && finished.begin()->first == written) {
            out << finished.begin()->second << std::flush;
            finished.erase(finished.begin());
            ++written;
        }
    }
};
} // namespace

std::size_t run_sweep(const SweepOptions& opt, const std::atomic<bool>& stop,
                      const std::function<void(const SweepProgress&)>& progress) {
    if (opt.shard_count < 1 || opt.shard_index < 1 || opt.shard_index > opt.shard_count)
        throw std::invalid_argument("--shard: I/N needs 1 <= I <= N");
    const std::string faults = faults_label(opt.faults);
    const std::string strategy = strategy_label(opt.wander, opt.exit_home);
    const std::vector<std::uint64_t> todo = seeds_to_run(opt, seeds_done(opt.out, opt.chart, opt.space.empty() ? opt.scenario : opt.space, faults, strategy));
    // Loading the scenario once, up front, reports a bad file before any work.
    if (!opt.scenario.empty()) load_scenario(opt.scenario);
    if (!opt.space.empty()) load_space(opt.space);

    std::ofstream out(opt.out, std::ios::binary | std::ios::app);
    if (!out) throw std::runtime_error("cannot write '" + opt.out + "'");

    // Workers take the next seed until none is left, stop is set or one fails.
    const auto t0 = std::chrono::steady_clock::now();
    std::mutex mu;
    InOrder lines{out};
    std::atomic<std::size_t> next_take{0};
    std::exception_ptr failure;
    auto worker = [&]() {
        for (;;) {
            if (stop.load()) return;
            const std::size_t i = next_take.fetch_add(1);
            if (i >= todo.size()) return;
            std::string line;
            try {
                line = sweep_record(opt, todo[i]).dump() + "\n";
            } catch (...) {
                std::lock_guard<std::mutex> lock(mu);
                if (!failure) failure = std::current_exception();
                return;
            }
            std::lock_guard<std::mutex> lock(mu);
            lines.add(i, std::move(line));
            if (progress)
                progress({lines.written, todo.size(),
                          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
        }
    };
    std::vector<std::thread> threads;
    for (int k = 0; k < std::max(1, opt.jobs); ++k) threads.emplace_back(worker);
    for (auto& th : threads) th.join();
    if (!out) throw std::runtime_error("cannot write '" + opt.out + "'");
    if (failure) std::rethrow_exception(failure);
    return lines.written;
}

} // namespace forager::sim
