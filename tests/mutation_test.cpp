// The checker must report each deliberately broken variant of the `fixed`
// chart under exactly the checks that its break violates
// (mutation_variants.hpp), and every check must be broken by some variant.
#include <gtest/gtest.h>

#include <cctype>
#include <set>
#include <string>
#include <vector>

#include "mutation_catalog.hpp"
#include "statecharts/charts.hpp"
#include "verify/checks.hpp"
#include "verify/promela.hpp"

using namespace forager;
using namespace forager::mutation;

namespace {

std::vector<std::string> violated(const verify::Report& r) {
    std::vector<std::string> out;
    for (const auto& c : r.checks)
        if (!c.holds()) out.push_back(c.name);
    return out;
}

std::vector<std::string> mutant_names() {
    std::vector<std::string> names;
    for (const auto& m : mutants()) names.push_back(m.name);
    return names;
}

} // namespace

// The control is fixed's table as copied into mutation_variants.hpp: the same
// chart, down to the last row and guard, as the one forager ships.
TEST(Mutation, ControlIsTheShippedChart) {
    const auto control = mutant_named("control").make();
    std::string promela = verify::to_promela(control->graph());
    const std::string name = "chart 'control'";
    ASSERT_NE(promela.find(name), std::string::npos);
    promela.replace(promela.find(name), name.size(), "chart 'fixed'");
    EXPECT_EQ(promela, verify::to_promela(make_chart("fixed")->graph()));
}

TEST(Mutation, EveryCheckIsBrokenBySomeVariant) {
    std::set<std::string> broken;
    for (const auto& m : mutants()) broken.insert(m.breaks.begin(), m.breaks.end());
    const verify::Report fixed = verify::check_chart(*make_chart("fixed"));
    ASSERT_EQ(fixed.checks.size(), 11u);
    for (const auto& c : fixed.checks) EXPECT_TRUE(broken.count(c.name)) << "no variant breaks " << c.name;
}

class MutationBreaks : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Variants, MutationBreaks, ::testing::ValuesIn(mutant_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                             std::string n = i.param;
                             for (char& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                             return n;
                         });

TEST_P(MutationBreaks, ExactlyItsChecks) {
    const Mutant& m = mutant_named(GetParam());
    const verify::Report r = verify::check_chart(*m.make());
    EXPECT_EQ(violated(r), m.breaks);
}
