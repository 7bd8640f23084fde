// forager requirements: the requirements matrix, paper sentence -> requirement
// -> verdict on each chart, as docs/verification.md carries it (generated).
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "statecharts/charts.hpp"
#include "verify/checks.hpp"
#include "verify/requirements.hpp"

namespace forager::cli {
namespace {

std::string cell(const verify::RequirementResult& q) {
    if (q.not_applicable) return "n/a";
    if (q.check.holds()) return "holds";
    return "**violated** (" + std::to_string(q.check.findings.size()) + (q.check.findings.size() == 1 ? " state)" : " states)");
}

// '|' would end a Markdown cell.
std::string escaped(const std::string& s) {
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

std::string matrix(const std::vector<std::string>& charts) {
    std::vector<verify::Report> reports;
    for (const auto& c : charts) reports.push_back(verify::check_chart(*make_chart(c)));
    std::ostringstream o;
    o << "| requirement | from | the words | in FRET's form |";
    for (const auto& c : charts) o << " " << c << " |";
    o << "\n|---|---|---|---|";
    for (std::size_t i = 0; i < charts.size(); ++i) o << "---|";
    o << "\n";
    const auto& reqs = verify::requirements();
    for (std::size_t k = 0; k < reqs.size(); ++k) {
        const auto& r = reqs[k];
        o << "| `" << r.id << "` | " << r.source << " | \"" << escaped(r.sentence) << "\" | " << escaped(verify::fret_sentence(r)) << " |";
        for (const auto& rep : reports) o << " " << cell(rep.requirements[k]) << " |";
        o << "\n";
    }
    o << "\nNot applicable, and why:\n\n";
    for (const auto& r : reqs)
        for (const auto& n : r.not_for)
            if (std::find(charts.begin(), charts.end(), n.chart) != charts.end())
                o << "- `" << r.id << "` on `" << n.chart << "`: " << n.reason << "\n";
    return o.str();
}

} // namespace

Run add_requirements(CLI::App& app) {
    auto* cmd = app.add_subcommand("requirements", "print the requirements matrix: each paper sentence, its requirement and its verdict on each chart (Markdown)");
    auto charts = std::make_shared<std::vector<std::string>>(std::vector<std::string>{"paper", "fixed"});
    cmd->add_option("--charts", *charts, "the charts to give verdicts for, in column order")
        ->check(CLI::IsMember(chart_names()))
        ->capture_default_str();
    return [cmd, charts]() -> int {
        if (!cmd->parsed()) return -1;
        std::cout << matrix(*charts);
        return 0;
    };
}

} // namespace forager::cli
