// Every counterexample `forager check --trace-dir` writes is a reproducible
// test case: fed to a fresh copy of the chart it fires the same rows and
// reaches the same states (a lasso's cycle comes back to where it started).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "statecharts/charts.hpp"
#include "verify/checks.hpp"
#include "verify/trace.hpp"

using namespace forager;
namespace fs = std::filesystem;

class Replay : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Charts, Replay, ::testing::Values("paper", "fixed"));

TEST_P(Replay, EveryTraceTheCommandWritesReplays) {
    const fs::path dir = fs::temp_directory_path() / ("forager_traces_" + GetParam() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const std::string cmd = std::string(FORAGER_BIN) + " check --chart " + GetParam() + " --trace-dir '" +
                            dir.string() + "' >/dev/null";
    const int rc = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(rc));
    EXPECT_EQ(WEXITSTATUS(rc), GetParam() == "paper" ? 1 : 0);

    auto chart = make_chart(GetParam());
    const verify::Report report = verify::check_chart(*chart);
    std::size_t with_trace = 0;
    for (const auto& c : report.checks)
        for (const auto& f : c.findings) with_trace += f.trace.steps.empty() ? 0 : 1;
    for (const auto& q : report.requirements) // a requirement's findings are traces too
        for (const auto& f : q.check.findings) with_trace += f.trace.steps.empty() ? 0 : 1;

    std::size_t replayed = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        std::ifstream in(entry.path());
        const auto j = nlohmann::json::parse(in);
        const verify::Trace t = verify::trace_from_json(j, chart->graph());
        EXPECT_EQ(verify::replay(t, *chart), "") << entry.path();
        ++replayed;
    }
    EXPECT_EQ(replayed, with_trace);
    fs::remove_all(dir);
    if (GetParam() == "paper") {
        EXPECT_GT(replayed, 10u);
    }
}

TEST(Replay, ATamperedTraceIsCaught) {
    auto chart = make_chart("paper");
    const verify::Report report = verify::check_chart(*chart);
    for (const auto& c : report.checks) {
        if (c.name != "livelock") continue;
        verify::Trace t = c.findings.at(0).trace;
        ASSERT_FALSE(t.steps.empty());
        t.steps.back().row = (t.steps.back().row + 1) % static_cast<int>(chart->graph().rows.size());
        EXPECT_NE(verify::replay(t, *chart), "");
        return;
    }
    FAIL() << "no livelock finding on the paper chart";
}

TEST(Replay, HomeAreaLivelockPassesThroughReleaseAndExitHomeWithTouchHeld) {
    auto chart = make_chart("paper");
    const verify::Report report = verify::check_chart(*chart);
    const ChartGraph& g = chart->graph();
    bool found = false;
    for (const auto& c : report.checks) {
        if (c.name != "livelock") continue;
        for (const auto& f : c.findings) {
            const auto& steps = f.trace.steps;
            bool released = false;
            for (const auto& s : steps) released = released || g.states[static_cast<std::size_t>(s.leaf)].path == "Release";
            if (!released || f.trace.cycle_start < 0) continue;
            const auto& cycle_state = g.states[static_cast<std::size_t>(steps.back().leaf)].path;
            if (cycle_state.rfind("ExitHome", 0) != 0) continue;
            for (std::size_t i = static_cast<std::size_t>(f.trace.cycle_start); i < steps.size(); ++i)
                EXPECT_TRUE(steps[i].v[Pred::touch]) << "touch is held through the cycle";
            found = true;
        }
    }
    EXPECT_TRUE(found) << "the paper's home-area stuck case is not reported";
}
