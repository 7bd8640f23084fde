// Times `forager check` (in process, and end to end as a command) beside
// SPIN's pipeline on the exported model, same machine, same run.
//   build/release/check_bench [path/to/forager]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "statecharts/charts.hpp"
#include "verify/checks.hpp"
#include "verify/promela.hpp"
#include "verify/requirements.hpp"

namespace fs = std::filesystem;
using forager::make_chart;

namespace {
double median_ms(int runs, const std::function<void()>& f) {
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) {
        const auto a = std::chrono::steady_clock::now();
        f();
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

void sh(const std::string& cmd) {
    if (std::system(cmd.c_str()) != 0) {
        std::fprintf(stderr, "check_bench: failed: %s\n", cmd.c_str());
        std::exit(2);
    }
}
} // namespace

int main(int argc, char** argv) {
    const std::string forager = argc > 1 ? argv[1] : (fs::path(argv[0]).parent_path() / "forager").string();
    const fs::path dir = fs::temp_directory_path() / ("forager_check_bench_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string cd = "cd '" + dir.string() + "' && ";
    std::printf("%-6s %14s %14s %16s %18s %20s %18s %8s %8s %8s\n", "chart", "check in-proc", "requirements", "forager check",
                "SPIN -l pipeline", "SPIN all 11 checks", "SPIN requirements", "ratio-l", "ratio", "ratio-r");
    for (const char* name : {"paper", "fixed"}) {
        const auto chart = make_chart(name);
        const double inproc = median_ms(21, [&] { (void)forager::verify::check_chart(*chart); });
        // The requirements alone, on the explored graph (their share of the in-process time).
        const forager::verify::ChartFacts facts(chart->graph());
        const forager::verify::Graph graph = forager::verify::explore(*chart, facts);
        const double reqs = median_ms(21, [&] { (void)forager::verify::check_requirements(facts, graph); });
        const double e2e = median_ms(11, [&] { sh(forager + " check --chart " + name + " >/dev/null || test $? -eq 1"); });
        std::ofstream(dir / "model.pml") << forager::verify::to_promela(chart->graph());
        const std::string pan = " -o pan pan.c >/dev/null 2>&1 && ./pan -m1000000 ";
        const std::string safety = " -DNOCLAIM" + pan + ">/dev/null 2>&1";
        const double spin_l = median_ms(3, [&] { sh(cd + "spin -a model.pml >/dev/null && cc -DNP" + pan + "-l >/dev/null"); });
        const double spin_all = median_ms(1, [&] {
            sh(cd + "spin -a model.pml >/dev/null && cc" + safety); // unreachable: pan's unreached code
            sh(cd + "cc" + pan + ">/dev/null 2>&1");
            for (const char* claim : {"deadlock", "live_grasp", "live_battery"}) sh(cd + "./pan -m1000000 -a -N " + claim + " >/dev/null 2>&1");
            sh(cd + "spin -a model.pml >/dev/null && cc -DNP" + pan + "-l >/dev/null");
            for (const char* check : {"conflict", "inv.no-wander-holding", "inv.battery-heads-home", "inv.release-at-hive",
                                      "inv.rest-at-home", "inv.no-backoff-restart-by-edge"})
                sh(cd + "spin -D" + forager::verify::promela_switch(check) + " -a model.pml >/dev/null && cc" + safety);
        });
        // Every requirement's ltl claim, one pan run each (tests/spin_crosscheck_test.cpp's claims).
        const double spin_req = median_ms(1, [&] {
            sh(cd + "spin -DCHECK_REQUIREMENTS -a model.pml >/dev/null && cc" + pan + ">/dev/null 2>&1");
            for (const auto& r : forager::verify::requirements())
                sh(cd + "./pan -m1000000 -a -N " + forager::verify::requirement_claim(r.id) + " >/dev/null 2>&1");
        });
        std::printf("%-6s %11.2f ms %11.2f ms %13.2f ms %15.0f ms %17.0f ms %15.0f ms %7.0fx %7.0fx %7.0fx\n", name, inproc, reqs, e2e,
                    spin_l, spin_all, spin_req, spin_l / e2e, spin_all / e2e, spin_req / e2e);
    }
    std::printf("ratio-l: SPIN's -l pipeline (one verdict) / forager check end to end (all 11 verdicts and every requirement); "
                "ratio: SPIN's pipelines for all 11 verdicts / forager check end to end; "
                "ratio-r: SPIN's ltl claim of every requirement / forager check end to end\n");
    std::printf("(SPIN -l pipeline: spin -a + cc -DNP + ./pan -l, median of 3; all checks: 8 cc runs, as tests/spin_crosscheck_test.cpp; "
                "requirements: one cc, one ./pan -a -N per requirement; requirements column: forager's check of them alone, in process)\n");
    return 0;
}
