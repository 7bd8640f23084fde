#include "verify/report.hpp"

#include <sstream>

#include "verify/model.hpp"

namespace forager::verify {

namespace {
void format_findings(std::ostream& o, const CheckResult& c, const ChartGraph& g, int initial_leaf, int traces) {
    o << "\n" << c.name << ": " << c.findings.size() << " finding" << (c.findings.size() == 1 ? "" : "s") << "\n";
    for (std::size_t i = 0; i < c.findings.size(); ++i) {
        const auto& f = c.findings[i];
        o << "  [" << i + 1 << "] " << f.summary << "\n";
        if (static_cast<int>(i) < traces && !f.trace.steps.empty()) o << format(f.trace, g, initial_leaf);
    }
}

nlohmann::json findings_json(const CheckResult& c, const ChartGraph& g) {
    nlohmann::json findings = nlohmann::json::array();
    for (const auto& f : c.findings) {
        nlohmann::json jf = {{"summary", f.summary}};
        if (!f.trace.steps.empty()) jf["trace"] = to_json(f.trace, g, c.name, f.summary);
        findings.push_back(jf);
    }
    return findings;
}
} // namespace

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
    o << "requirements (the paper's rules and forager's changes, spec/requirements.cpp):\n";
    for (const auto& q : r.requirements) {
        std::string name = q.req->id;
        name.resize(32, '.');
        o << "  " << name << " "
          << (q.not_applicable ? "n/a" : q.check.holds() ? "holds" : "VIOLATED (" + std::to_string(q.check.findings.size()) + ")")
          << "   " << (q.not_applicable ? std::string("to this chart: ") + q.not_applicable : std::string(q.req->source)) << "\n";
    }
    for (const auto& c : r.checks)
        if (!c.holds()) format_findings(o, c, g, r.initial_leaf, traces);
    for (const auto& q : r.requirements) {
        if (q.holds()) continue;
        o << "\n" << q.req->id << " (" << q.req->source << "): \"" << q.req->sentence << "\"\n  " << q.check.title << "\n  "
          << formal_meaning(*q.req);
        format_findings(o, q.check, g, r.initial_leaf, traces);
    }
    o << "\nverdict: " << (r.holds() ? "all checks and requirements hold" : "violations found") << "\n";
    return o.str();
}

nlohmann::json report_json(const Report& r, const ChartGraph& g) {
    nlohmann::json checks = nlohmann::json::array();
    for (const auto& c : r.checks)
        checks.push_back({{"name", c.name}, {"title", c.title}, {"holds", c.holds()}, {"findings", findings_json(c, g)}});
    nlohmann::json reqs = nlohmann::json::array();
    for (const auto& q : r.requirements) {
        const Requirement& x = *q.req;
        nlohmann::json j = {{"id", x.id},       {"source", x.source},       {"sentence", x.sentence},
                            {"fret", q.check.title}, {"formal", formal_meaning(x)}, {"scope", x.scope},
                            {"condition", x.condition}, {"response", x.response}, {"scope_leaves", q.scope_leaves},
                            {"verdict", q.not_applicable ? "n/a" : q.check.holds() ? "holds" : "violated"},
                            {"findings", findings_json(q.check, g)}};
        if (q.not_applicable) j["not_applicable"] = q.not_applicable;
        reqs.push_back(j);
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
            {"checks", checks},
            {"requirements", reqs}};
}

} // namespace forager::verify
