// The requirements table (spec/requirements.cpp) and the expression reader
// it and `forager mutate` share (spec/bool_expr.hpp).
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "statecharts/charts.hpp"
#include "spec/bool_expr.hpp"
#include "verify/checks.hpp"
#include "verify/requirements.hpp"
#include "spec/valuation_set.hpp"

using namespace forager;
using namespace forager::verify;
using forager::spec::ValuationSet;
using forager::spec::support_of;

// Every guard the charts print reads back to its text, the same
// predicates and the same function: a mutant's guard starts from exactly the
// compiled one.
TEST(BoolExpr, EveryGuardReadsBackToItsTextAndItsFunction) {
    for (const auto& name : chart_names())
        for (const ExitMode exit : {ExitMode::BackoffTurn, ExitMode::EdgeFollow}) {
            const auto chart = make_chart(name, exit);
            for (const RowInfo& r : chart->graph().rows) {
                const BoolExpr e = parse_bool_expr(r.guard_expanded);
                // the text, but for the parentheses of a one-term conjunction around a disjunction (all<any<...>>)
                EXPECT_TRUE(print(e) == r.guard_expanded || "(" + print(e) + ")" == r.guard_expanded) << name << ": " << r.guard_expanded;
                EXPECT_EQ(print(parse_bool_expr(print(e))), print(e));
                const ValuationSet set(e);
                EXPECT_EQ(support_of(e), r.support) << name << ": " << r.guard_expanded;
                for (unsigned b = 0; b < (1u << kPredCount); ++b) {
                    const Predicates v{static_cast<std::uint16_t>(b)};
                    const auto atom = [v](const std::string& a) {
                        for (Pred p : kAllPreds)
                            if (a == pred_name(p)) return v[p];
                        return false;
                    };
                    ASSERT_EQ(set.contains(v), r.eval(v)) << name << ": " << r.guard_expanded << " under " << to_string(v);
                    if (b % 251 == 0) {
                        ASSERT_EQ(eval(e, atom), r.eval(v)) << name << ": " << r.guard_expanded; // the tree walk too
                    }
                }
            }
        }
}

TEST(BoolExpr, BadTextIsRefusedWithItsColumn) {
    for (const char* bad : {"edge &&", "(edge", "edge obj", "&& edge", ""}) {
        try {
            parse_bool_expr(bad);
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("column"), std::string::npos) << e.what();
        }
    }
    const auto chart = make_chart("fixed");
    EXPECT_THROW(holds_under(parse_bool_expr("@Wandr && obj"), chart->graph(), 1, Predicates{}), std::invalid_argument);
}

// Every requirement names known predicates and phases, each state atom is a
// state of some shipped chart, and on every chart it either has leaves in
// scope or says why it does not apply.
TEST(Requirements, EveryTermMeansSomethingAndEveryChartIsAccountedFor) {
    std::set<std::string> ids;
    for (const auto& r : requirements()) {
        EXPECT_TRUE(ids.insert(r.id).second) << r.id;
        for (const char* set : {r.scope, r.response, r.condition}) {
            for (const auto& atom : atoms(parse_bool_expr(set))) {
                if (atom[0] == '@' || is_predicate(atom) || (set == r.response && remains(r))) continue; // in_set throws on an unknown phase, below
                bool found = false;
                for (const auto& name : chart_names())
                    for (const ExitMode exit : {ExitMode::BackoffTurn, ExitMode::EdgeFollow})
                        found = found || make_chart(name, exit)->graph().find_state(atom) >= 0;
                EXPECT_TRUE(found) << r.id << ": no chart has a state '" << atom << "'";
            }
        }
        for (const auto& n : r.not_for) {
            const auto& names = chart_names();
            EXPECT_NE(std::find(names.begin(), names.end(), n.chart), names.end()) << r.id << ": " << n.chart;
        }
    }
    for (const auto& name : chart_names()) {
        const Report rep = check_chart(*make_chart(name));
        ASSERT_EQ(rep.requirements.size(), requirements().size());
        for (const auto& q : rep.requirements)
            EXPECT_TRUE(q.not_applicable != nullptr || q.scope_leaves > 0) << name << ": " << q.req->id << " holds vacuously";
    }
}

// fixed meets every requirement; paper breaks the ones its literal
// negotiators break, and no other. fixed-v1 and fixed-v2, the charts before
// change 29, answer the hive a tick late where the line is seen with it.
TEST(Requirements, VerdictsOnTheShippedCharts) {
    const std::map<std::string, std::set<std::string>> violated = {
        {"fixed", {}},
        {"paper", {"release.at-hive", "release.then-exit", "battery.home", "battery.stop-at-hive", "avoid.backoff-lasts",
                   "avoid.turn-lasts", "return.scan-goes-on"}},
        {"fixed-v2", {"release.at-hive", "night.rest", "battery.stop-at-hive"}},
        {"fixed-v1", {"release.at-hive", "night.rest", "battery.stop-at-hive"}},
    };
    for (const auto& [name, want] : violated) {
        const Report rep = check_chart(*make_chart(name));
        std::set<std::string> got;
        for (const auto& q : rep.requirements)
            if (!q.holds()) got.insert(q.req->id);
        EXPECT_EQ(got, want) << name;
    }
}

// A violation is a counterexample like any check's: the trace ends on the
// step in scope, under the condition, into a state outside the response.
TEST(Requirements, AViolationEndsOnTheStepThatBreaksIt) {
    const auto chart = make_chart("paper");
    const Report rep = check_chart(*chart);
    const ChartGraph& g = chart->graph();
    for (const auto& q : rep.requirements) {
        if (q.holds()) continue;
        const BoolExpr scope = parse_bool_expr(q.req->scope), cond = parse_bool_expr(q.req->condition),
                       resp = parse_bool_expr(q.req->response);
        for (const auto& f : q.check.findings) {
            ASSERT_FALSE(f.trace.steps.empty()) << q.req->id;
            const auto& last = f.trace.steps.back();
            const int from = f.trace.steps.size() > 1 ? f.trace.steps[f.trace.steps.size() - 2].leaf : rep.initial_leaf;
            EXPECT_TRUE(in_set(scope, g, from)) << q.req->id << ": " << f.summary;
            EXPECT_TRUE(holds_under(cond, g, from, last.v)) << q.req->id << ": " << f.summary;
            if (remains(*q.req)) {
                EXPECT_NE(last.leaf, from) << q.req->id << ": " << f.summary;
            } else {
                EXPECT_FALSE(in_set(resp, g, last.leaf)) << q.req->id << ": " << f.summary;
            }
            auto replayed = chart->clone();
            EXPECT_EQ(replay(f.trace, *replayed), "") << q.req->id;
        }
    }
}
