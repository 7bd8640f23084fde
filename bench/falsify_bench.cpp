// falsify_bench: how fast each method falsifies, and what falsify finds in the
// recommended chart (docs/falsify.md quotes the figures with this command).
//   build/release/falsify_bench [trials=10] [fixed_budget=2000] [jobs=2]
// 1. `paper` / inside on spaces/paper-family.toml: K trials per method, budget
//    200: falsified k/K, mean simulations to the first violation, the search's
//    own share of the wall time (proposing, bookkeeping; not missions).
// 2. `fixed` / inside on spaces/default-arena.toml, K/2 trials per method,
//    budget 100: a rarer failure, where the methods differ.
// 3. `fixed` on the paper family, every property but delivers, --all, one cem
//    trial: the distinct failures found, each shrunk.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

#include "falsify/falsify.hpp"
#include "sim/scenario.hpp"

using namespace forager;

namespace {
std::string scratch(const char* name) {
    const auto p = std::filesystem::temp_directory_path() / (std::string("falsify-bench-") + name);
    std::filesystem::remove_all(p);
    return p.string();
}

void methods_side_by_side(const char* chart, const char* space, int budget, int trials, int jobs) {
    falsify::FalsifyOptions o;
    o.chart = chart;
    o.space = std::string(FORAGER_SPACES) + "/" + space;
    o.properties = "inside";
    o.budget = budget;
    o.trials = trials;
    o.jobs = jobs;
    o.flaky_seeds = 20;
    o.out = scratch(chart);
    o.command = std::string("falsify_bench (") + chart + ", inside, " + space + ")";
    const auto r = falsify::run_falsify(o);
    std::cout << falsify::format_summary(o, r) << "\n";
}

void fixed_failure_modes(int budget, int jobs) {
    falsify::FalsifyOptions o;
    o.chart = "fixed";
    o.space = std::string(FORAGER_SPACES) + "/paper-family.toml";
    o.properties = "inside,no-loss,no-stuck,released-at-home,battery-home";
    o.budget = budget;
    o.methods = {falsify::Method::Cem};
    o.all = true;
    o.jobs = jobs;
    o.out = scratch("fixed-all");
    o.command = "falsify_bench (fixed, every property but delivers, --all)";
    const auto r = falsify::run_falsify(o);
    std::cout << falsify::format_summary(o, r);
    std::set<std::string> modes;
    for (const auto& f : r.failures) {
        const sim::Scenario sc = sim::parse_scenario(f.shrunk.text, f.file);
        std::printf("  %s: %zu objects, %zu obstacles after shrinking; %s %s\n", f.file.c_str(), sc.arena.objects.size(),
                    sc.arena.obstacles.size(), verify::class_name(f.verdict.cls), f.verdict.check.c_str());
        modes.insert(f.property + "/" + verify::class_name(f.verdict.cls) + "/" + f.verdict.check);
    }
    std::printf("distinct failure modes (property, class, check): %zu within %d simulations (files in %s)\n", modes.size(), budget,
                o.out.c_str());
}
} // namespace

int main(int argc, char** argv) {
    const int trials = argc > 1 ? std::atoi(argv[1]) : 10;
    const int budget = argc > 2 ? std::atoi(argv[2]) : 2000;
    const int jobs = argc > 3 ? std::atoi(argv[3]) : 2;
    if (trials < 1 || budget < 1 || jobs < 1) {
        std::fprintf(stderr, "usage: falsify_bench [trials>=1] [fixed_budget>=1] [jobs>=1]\n");
        return 2;
    }
    methods_side_by_side("paper", "paper-family.toml", 200, trials, jobs);
    methods_side_by_side("fixed", "default-arena.toml", 100, std::max(1, trials / 2), jobs);
    fixed_failure_modes(budget, jobs);
    return 0;
}
