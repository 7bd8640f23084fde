#include "verify/report.hpp"

#include <sstream>

#include "verify/model.hpp"

namespace forager::verify {

std::string format_report(const Report& r, const ChartGraph& g, int traces) {
    std::ostringstream o;
    o << "forager check: chart '" << r.chart << "'\n";
    o << "explored " << r.configurations << " configurations, " << r.nodes << " (configuration, environment) nodes, "
      << r.pairs << " (node, valuation) pairs, " << r.transitions << " transitions in " << r.explore_ms
      << " ms; checks took " << r.check_ms << " ms\n";
    o << "assumptions about the environment:\n";
    for (const auto& a : assumptions()) o << "  " << a.name << ": " << a.text << "\n";
    o << "checks:\n";
    for (const auto& c : r.checks) {
        std::string name = c.name;
        name.resize(32, '.');
        o << "  " << name << " " << (c.holds() ? "holds" : "VIOLATED (" + std::to_string(c.findings.size()) + ")")
          << "   " << c.title << "\n";
    }
    for (const auto& c : r.checks) {
        if (c.holds()) continue;
        o << "\n" << c.name << ": " << c.findings.size() << " finding" << (c.findings.size() == 1 ? "" : "s") << "\n";
        for (std::size_t i = 0; i < c.findings.size(); ++i) {
            const auto& f = c.findings[i];
            o << "  [" << i + 1 << "] " << f.summary << "\n";
            if (static_cast<int>(i) < traces && !f.trace.steps.empty()) o << format(f.trace, g, r.initial_leaf);
        }
    }
    o << "\nverdict: " << (r.holds() ? "all checks hold" : "violations found") << "\n";
    return o.str();
}

nlohmann::json report_json(const Report& r, const ChartGraph& g) {
    nlohmann::json checks = nlohmann::json::array();
    for (const auto& c : r.checks) {
        nlohmann::json findings = nlohmann::json::array();
        for (const auto& f : c.findings) {
            nlohmann::json jf = {{"summary", f.summary}};
            if (!f.trace.steps.empty()) jf["trace"] = to_json(f.trace, g, c.name, f.summary);
            findings.push_back(jf);
        }
        checks.push_back({{"name", c.name}, {"title", c.title}, {"holds", c.holds()}, {"findings", findings}});
    }
    nlohmann::json as = nlohmann::json::array();
    for (const auto& a : assumptions()) as.push_back({{"name", a.name}, {"text", a.text}});
    return {{"chart", r.chart},
            {"holds", r.holds()},
            {"explored",
             {{"configurations", r.configurations},
              {"nodes", r.nodes},
              {"pairs", r.pairs},
              {"transitions", r.transitions},
              {"explore_ms", r.explore_ms},
              {"check_ms", r.check_ms}}},
            {"assumptions", as},
            {"checks", checks}};
}

} // namespace forager::verify
