#pragma once
// Deliberately broken variants of the `fixed` chart, for the mutation tests
// (split over two files: each variant is a Boost.MSM machine, slow to compile).
#include <algorithm>
#include <string>
#include <vector>

#include "statecharts/fixed_parts.hpp"
#include "statecharts/msm_reflect.hpp"
#include "verify/checks.hpp"

namespace forager::mutation {
using namespace forager::fixed_parts;

template <class Top>
inline verify::Report check_of(const char* name) {
    static const ChartGraph graph = msm_reflect::read_graph<Top>(name);
    const msm_reflect::MsmChart<Top> chart(graph);
    return verify::check_chart(chart);
}

inline std::vector<std::string> violated(const verify::Report& r) {
    std::vector<std::string> out;
    for (const auto& c : r.checks)
        if (!c.holds()) out.push_back(c.name);
    return out;
}

inline bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

// The rows of the fixed top-level table that no mutant changes.
#define FIXED_ROWS_EXCEPT_GRASP_AND_RELEASE_EXITS                                          \
    Go<Search, Night, all<work_over, R<N::N3>, no<batt_low>>>,                             \
        Go<Search, BatteryLow, all<batt_low, R<N::N3>>>,                                   \
        Go<Grasp, Return, all<grip_done, obj, R<N::fixed::N5>, no<batt_low>>>,             \
        Go<Grasp, Reopen, all<grip_done, no<obj>, no<batt_low>>>,                          \
        Go<Grasp, BatteryLow, all<batt_low, R<N::N3>>>,                                    \
        Go<Return, Reopen, all<no<hive>, R<N::fixed::N6>>>,                                \
        Go<Return, BatteryLow, all<batt_low, R<N::N3>>>,                                   \
        Go<Reopen, Search, all<grip_done, no<batt_low>>>,                                  \
        Go<Reopen, BatteryLow, all<batt_low, R<N::N3>>>,                                   \
        Go<Release, Night, all<grip_done, work_over, R<N::N3>, no<batt_low>>>,             \
        Go<Release, BatteryLow, all<batt_low, R<N::N3>>>,                                  \
        Go<ExitHome, Search, all<turn_done, R<N::fixed::N4>>>,                             \
        Go<ExitHome, Night, all<turn_done, work_over, R<N::N3>, no<batt_low>>>,            \
        Go<ExitHome, BatteryLow, all<batt_low, R<N::N3>>>,                                 \
        Go<Night, BatteryLow, all<batt_low, R<N::N3>>>

// The fixed top-level table with its four rows that the mutants change
// given as parameters (NightExit may be left out).
template <class SearchGrasp, class ReturnHome, class ReleaseExit, class... NightExit>
struct Variant_ : Machine<Variant_<SearchGrasp, ReturnHome, ReleaseExit, NightExit...>> {
    static constexpr const char* name = "variant";
    using initial_state = Search;
    struct transition_table
        : boost::mpl::vector<SearchGrasp, ReturnHome, ReleaseExit, NightExit..., FIXED_ROWS_EXCEPT_GRASP_AND_RELEASE_EXITS> {};
};

using SearchGrasp = Go<Search, Grasp, all<obj, R<N::N3>, no<hive>, no<work_over>, no<batt_low>>>;
using ReturnHome = Go<Return, Release, all<hive, no<batt_low>>>;
using ReleaseExit = Go<Release, ExitHome, all<grip_done, R<N::fixed::N7>, no<batt_low>>>;
using NightExit = Go<Night, ExitHome, all<rest_over, no<batt_low>>>;

// As shipped (the control: every check holds).
using Control = Sub<Variant_<SearchGrasp, ReturnHome, ReleaseExit, NightExit>>;
// A guard term dropped: Search -> Grasp loses !batt_low.
using DroppedTerm = Sub<Variant_<Go<Search, Grasp, all<obj, R<N::N3>, no<hive>, no<work_over>>>, ReturnHome, ReleaseExit, NightExit>>;
// A target swapped: at the hive the robot searches on instead of releasing.
using SwappedTarget = Sub<Variant_<SearchGrasp, Go<Return, Search, all<hive, no<batt_low>>>, ReleaseExit, NightExit>>;
// An exit removed: nothing leaves Night after the rest.
using RemovedExit = Sub<Variant_<SearchGrasp, ReturnHome, ReleaseExit>>;
// Two guards made to overlap: Release -> ExitHome no longer excludes work over.
using Overlap = Sub<Variant_<SearchGrasp, ReturnHome, Go<Release, ExitHome, all<grip_done, no<batt_low>>>, NightExit>>;

} // namespace forager::mutation
