// SPIN's verdicts on the exported Promela model equal forager's, check by
// check, on both charts. Needs Debian's spin and a C compiler (setup.sh).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "statecharts/charts.hpp"
#include "verify/checks.hpp"
#include "verify/promela.hpp"

using namespace forager;
namespace fs = std::filesystem;

namespace {

struct Pan {
    int errors = -1;       // what pan reported
    bool complete = false; // the search was not cut short
    std::string output;
};

class Spin {
public:
    // "fixed", or "fixed:edge-follow" for the chart with the paper's first exit strategy.
    explicit Spin(const std::string& chart) : dir_(fs::temp_directory_path() / ("forager_spin_" + chart + "_" + std::to_string(::getpid()))) {
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        const auto colon = chart.find(':');
        chart_ = make_chart(chart.substr(0, colon), colon == std::string::npos ? ExitMode::BackoffTurn : ExitMode::EdgeFollow);
        std::ofstream(dir_ / "model.pml") << verify::to_promela(chart_->graph());
    }
    ~Spin() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    Spin(const Spin&) = delete;
    Spin& operator=(const Spin&) = delete;
    const Chart& chart() const { return *chart_; }

    // spin -a [-Dflag] model.pml && cc [-DNP] -o pan pan.c && ./pan ARGS
    Pan run(const std::string& spin_flag, const std::string& cc_flag, const std::string& pan_args) {
        const std::string cmd = "cd '" + dir_.string() + "' && spin " + spin_flag + " -a model.pml >spin.log 2>&1 && cc " +
                                cc_flag + " -o pan pan.c >cc.log 2>&1 && ./pan -m1000000 " + pan_args + " >pan.log 2>&1";
        Pan p;
        if (std::system(cmd.c_str()) != 0) {
            p.output = "failed: " + cmd;
            return p;
        }
        std::stringstream text;
        text << std::ifstream(dir_ / "pan.log").rdbuf();
        p.output = text.str();
        std::smatch m;
        if (std::regex_search(p.output, m, std::regex("errors: (\\d+)"))) p.errors = std::stoi(m[1]);
        p.complete = p.output.find("max search depth too small") == std::string::npos;
        return p;
    }

private:
    fs::path dir_;
    std::unique_ptr<Chart> chart_;
};

// SPIN's verdict for one of forager's checks: true = holds.
bool spin_holds(Spin& spin, const std::string& check, std::string& why) {
    Pan p;
    if (check == "unreachable") {
        p = spin.run("", "-DNOCLAIM", "");
        // Rows that never fire show up as unreached "fired = N" statements.
        std::set<int> unreached;
        const std::regex fired("\"fired = (\\d+)\"");
        for (auto it = std::sregex_iterator(p.output.begin(), p.output.end(), fired); it != std::sregex_iterator(); ++it)
            unreached.insert(std::stoi((*it)[1]));
        why = p.output;
        EXPECT_TRUE(p.complete) << why;
        return p.errors == 0 && unreached.empty();
    }
    if (check == "livelock") p = spin.run("", "-DNP", "-l");
    else if (check == "deadlock") p = spin.run("", "", "-a -N deadlock");
    else if (check == "live.grasp-released") p = spin.run("", "", "-a -N live_grasp");
    else if (check == "live.battery-stops-home") p = spin.run("", "", "-a -N live_battery");
    else p = spin.run("-D" + verify::promela_switch(check), "-DNOCLAIM", ""); // conflict and the invariants
    why = p.output;
    EXPECT_GE(p.errors, 0) << why;
    EXPECT_TRUE(p.complete) << why;
    return p.errors == 0;
}

} // namespace

class SpinAgrees : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Charts, SpinAgrees, ::testing::Values("paper", "fixed", "fixed:edge-follow"),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                             std::string n = i.param;
                             for (char& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                             return n;
                         });

TEST_P(SpinAgrees, OnEveryCheck) {
    Spin spin(GetParam());
    const verify::Report report = verify::check_chart(spin.chart());
    ASSERT_EQ(report.checks.size(), 11u);
    int violated = 0;
    for (const auto& c : report.checks) {
        std::string why;
        const bool spin_says = spin_holds(spin, c.name, why);
        EXPECT_EQ(spin_says, c.holds()) << GetParam() << " " << c.name << ": forager says "
                                        << (c.holds() ? "holds" : "violated") << ", SPIN says "
                                        << (spin_says ? "holds" : "violated") << "\n" << why;
        violated += c.holds() ? 0 : 1;
    }
    // The paper chart must give SPIN something to find, the fixed one nothing.
    if (GetParam().rfind("paper", 0) == 0) EXPECT_GE(violated, 5);
    else EXPECT_EQ(violated, 0);
}

TEST(Promela, SwitchNamesFollowTheChecks) {
    EXPECT_EQ(verify::promela_switch("inv.rest-at-home"), "CHECK_INV_REST_AT_HOME");
    EXPECT_EQ(verify::promela_switch("conflict"), "CHECK_CONFLICT");
}
