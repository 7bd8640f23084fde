// forager mutate: the checker measured by the mutants it kills (verify/mutate.hpp).
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "cli/commands.hpp"
#include "core/atomic_file.hpp"
#include "options/numeric.hpp"
#include "options/strategy.hpp"
#include "statecharts/charts.hpp"
#include "verify/mutate.hpp"

namespace forager::cli {
namespace {

const char* fate_name(verify::Fate f) {
    switch (f) {
    case verify::Fate::killed: return "killed";
    case verify::Fate::equivalent: return "equivalent";
    case verify::Fate::survived: return "survived";
    }
    return "?";
}

struct Tally {
    int all = 0, killed = 0, equivalent = 0;
    bool judged() const { return all > equivalent; } // a score needs a mutant that is not equivalent
    double score() const { return 100.0 * killed / (all - equivalent); }
};

// "99.8%", or "-" with nothing to score.
std::string score_text(const Tally& x) {
    if (!x.judged()) return "-";
    std::ostringstream o;
    o << std::fixed << std::setprecision(1) << x.score() << "%";
    return o.str();
}

std::map<std::string, Tally> tally(const verify::MutationRun& run) {
    std::map<std::string, Tally> t;
    for (std::size_t i = 0; i < run.mutants.size(); ++i) {
        Tally& x = t[run.mutants[i].op];
        ++x.all;
        x.killed += run.results[i].fate == verify::Fate::killed;
        x.equivalent += run.results[i].fate == verify::Fate::equivalent;
    }
    return t;
}

std::string text(const verify::MutationRun& run) {
    std::ostringstream o;
    const auto t = tally(run);
    Tally total;
    o << "forager mutate: chart '" << run.chart << "', " << run.mutants.size() << " mutants of its table\n"
      << "  operator         mutants  killed  equivalent  survived   score\n";
    for (const auto& op : verify::mutation_operators()) {
        const Tally x = t.count(op) ? t.at(op) : Tally{};
        total.all += x.all;
        total.killed += x.killed;
        total.equivalent += x.equivalent;
        o << "  " << std::left << std::setw(16) << op << std::right << std::setw(8) << x.all << std::setw(8) << x.killed
          << std::setw(12) << x.equivalent << std::setw(10) << x.all - x.killed - x.equivalent << std::setw(8) << score_text(x) << "\n";
    }
    o << "  " << std::left << std::setw(16) << "all" << std::right << std::setw(8) << total.all << std::setw(8) << total.killed
      << std::setw(12) << total.equivalent << std::setw(10) << total.all - total.killed - total.equivalent << std::setw(8)
      << score_text(total) << "\n";
    o << "survivors (not killed, and not equivalent):\n";
    int survivors = 0;
    for (std::size_t i = 0; i < run.mutants.size(); ++i)
        if (run.results[i].fate == verify::Fate::survived) {
            o << "  " << run.mutants[i].op << ": " << run.mutants[i].what << "\n";
            ++survivors;
        }
    if (survivors == 0) o << "  none\n";
    return o.str();
}

nlohmann::json json(const verify::MutationRun& run) {
    nlohmann::json ops = nlohmann::json::object();
    for (const auto& [op, x] : tally(run))
        ops[op] = {{"mutants", x.all}, {"killed", x.killed}, {"equivalent", x.equivalent},
                   {"score", x.judged() ? nlohmann::json(x.score()) : nlohmann::json(nullptr)}};
    nlohmann::json ms = nlohmann::json::array();
    for (std::size_t i = 0; i < run.mutants.size(); ++i)
        ms.push_back({{"op", run.mutants[i].op},
                      {"what", run.mutants[i].what},
                      {"fate", fate_name(run.results[i].fate)},
                      {"killed_by", run.results[i].killed_by}});
    return {{"chart", run.chart}, {"operators", ops}, {"mutants", ms}};
}

} // namespace

Run add_mutate(CLI::App& app) {
    auto* cmd = app.add_subcommand("mutate", "edit the chart's table systematically and score the checks and requirements by the mutants they kill");
    struct Opts {
        std::string chart = "fixed";
        std::string json;
        std::optional<ExitMode> exit;
        int jobs = 0;
        std::vector<std::string> ops;
    };
    auto o = std::make_shared<Opts>();
    add_chart_option(*cmd, o->chart);
    options::add_exit_home_option(*cmd, o->exit);
    cmd->add_option("--json", o->json, "also write every mutant, its fate and what killed it as JSON to FILE");
    cmd->add_option("--operators", o->ops, "only these operators (default: all)")
        ->delimiter(',')
        ->check(CLI::IsMember(verify::mutation_operators()));
    cmd->add_option("--jobs", o->jobs, "mutants checked at once (default: the machine's cores)")->check(options::integer_in(1, 1024));
    return [cmd, o]() -> int {
        if (!cmd->parsed()) return -1;
        const auto chart = make_chart(o->chart, o->exit.value_or(ExitMode::BackoffTurn));
        const int jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        const verify::MutationRun run = verify::mutate(*chart, jobs, o->ops);
        if (!o->json.empty()) write_file_atomic(o->json, json(run).dump(2) + "\n");
        std::cout << text(run);
        std::cerr << "forager mutate: " << run.mutants.size() << " mutants in " << std::fixed << std::setprecision(1) << run.seconds
                  << " s with " << jobs << " jobs\n";
        return 0;
    };
}

} // namespace forager::cli
